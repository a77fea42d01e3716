/*  world.pl -- the MIC Planner's world model, as pure relations.

    The world is one term, threaded through every change as W0 -> W, so it
    can be reasoned about and tested without any I/O:

        w(Objects, Arm, Held)
          Objects  list of obj(Name, [X,Y,Z], [Pitch,Roll,Grip], [L,W,H], Attrs)
                   in insertion order (the order `world` lists them);
                   [X,Y,Z] is the centre of the object's bottom face (§3.2.1)
          Arm      arm([X,Y,Z], [Pitch,Roll,Grip]) or arm(unknown) after a
                   serial fault that left the position unknown
          Held     the name of the object in the gripper, or `nothing`

    Geometry follows the thesis: an object occupies the box of its features
    centred on (X,Y), from Z up to Z+H; a roll of 90 (mod 180) swaps L and W.
    The gripper's tool point is at the held object's bottom centre, so a held
    object moves with the arm.  Everything here is side-effect free; the
    current world is kept by world_store.pl (indexed, and asked about one
    place through a local world of this shape), and the planner
    (planner.pl) performs the motions.
*/

:- module(world,
          [ world_initial/1,              % -W
            world_objects/2,              % +W, -Names
            world_object/5,               % +W, ?Name, ?Loc, ?Ori, ?Feat
            world_object_attrs/3,         % +W, ?Name, ?Attrs
            world_arm/3,                  % +W, -Loc, -Ori
            world_held/2,                 % +W, -Held
            world_set_arm/4,              % +W0, +Loc, +Ori, -W
            world_set_arm_unknown/2,      % +W0, -W
            world_arm_known/1,            % +W
            world_set_held/3,             % +W0, +Held, -W
            world_add_object/3,           % +W0, +Obj, -W
            world_remove_object/3,        % +W0, +Name, -W
            world_update_object/4,        % +W0, +Name, :Update, -W
            world_object_box/3,           % +W, +Name, -Box
            object_box/2,                 % +Obj, -Box
            box_at/4,                     % +Feat, +Ori, +Loc, -Box
            boxes_overlap/2,              % +Box1, +Box2
            footprints_overlap/2,         % +Box1, +Box2
            world_point_occupant/4,       % +W, +Point, +Exclude, -Name
            world_rests_on/3,             % +W, ?Top, ?Bottom
            world_on_top_of/3,            % +W, +Name, -TopNames
            world_landing/4,              % +W, +Point, +Exclude, -Landing
            world_support_level/4,        % +W, +Point, +Exclude, -Z
            world_rest_level/3,           % +W, +Name, -Z
            world_column_offenders/4,     % +W, +Box, +Exclude, -Names
            world_centre_supported/2,     % +W, +Name
            world_problem/2,              % +W, -Why
            world_problem_of/3,           % +W, +Names, -Why
            world_box_offenders/4,        % +W, +Box, +Exclude, -Names
            world_box_free/3,             % +W, +Box, +Exclude
            world_max_top/3,              % +W, +Exclude, -Top
            world_melt/4,                 % +W0, +Part, +Into, -W
            nearby_spot/4,                % +W, +Cleared, +Moved, -Spot
            ring_point/2,                 % +[X0,Y0|_], -[X,Y]
            same_number/2,                % +A, +B
            same_point/2,                 % +P1, +P2
            finite_number/1,              % @Term
            world_name_problem/2,         % +Name, -Why
            world_keyword/1,              % ?Atom
            world_point_problem/2,        % +p(X,Y,Z,P,R,G), -Why
            world_loc_problem/2,          % +[X,Y,Z], -Why
            world_ori_problem/2,          % +[Pitch,Roll,Grip], -Why
            world_feat_problem/2,         % +[L,W,H], -Why
            world_attr_value_problem/2,   % +Value, -Why
            boxes_contact_pairs/2         % +[I-Box], -[I-J]
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled, for this file (issue 11)
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(render).

:- meta_predicate world_update_object(+, +, 2, -).

eps(1.0e-6).

%!  world_initial(-W) is det.
%
%   The three-part cell of Appendix A, the arm at the home pose.
world_initial(w([ obj(part1, [5,5,0],  [-90,0,1],   [1,1,1],       [colour-red,   shape-cube,  size-small]),
                  obj(part2, [5,-5,0], [-90,0,1.5], [1.5,1.5,1.5], [colour-green, shape-cube,  size-medium]),
                  obj(part3, [8,0,0],  [-90,0,2],   [4,2,1],       [colour-blue,  shape-block, size-large])
                ],
                arm([5,0,0], [-90,0,0]),
                nothing)).

%!  world_objects(+W, -Names) is det.
world_objects(w(Os, _, _), Names) :-
    maplist(obj_name, Os, Names).

obj_name(obj(N, _, _, _, _), N).

%!  world_object(+W, ?Name, ?Loc, ?Ori, ?Feat) is nondet.
world_object(w(Os, _, _), N, L, O, F) :-
    member(obj(N, L, O, F, _), Os).

%!  world_object_attrs(+W, ?Name, ?Attrs) is nondet.
world_object_attrs(w(Os, _, _), N, A) :-
    member(obj(N, _, _, _, A), Os).

%!  world_arm(+W, -Loc, -Ori) is semidet.  Fails when the position is unknown.
world_arm(w(_, arm(L, O), _), L, O).

world_arm_known(w(_, arm(_, _), _)).

world_held(w(_, _, H), H).

%!  world_set_arm(+W0, +Loc, +Ori, -W) is det.
%
%   Moves the arm; a held object keeps its bottom centre at the tool point.
world_set_arm(w(Os0, _, H), L, O, w(Os, arm(L, O), H)) :-
    (   H == nothing
    ->  Os = Os0
    ;   maplist(follow_arm(H, L), Os0, Os)
    ).

follow_arm(H, L, obj(H, _, O, F, A), obj(H, L, O, F, A)) :- !.
follow_arm(_, _, Obj, Obj).

world_set_arm_unknown(w(Os, _, H), w(Os, arm(unknown), H)).

world_set_held(w(Os, A, _), H, w(Os, A, H)).

world_add_object(w(Os0, A, H), Obj, w(Os, A, H)) :-
    append(Os0, [Obj], Os).

world_remove_object(w(Os0, A, H), N, w(Os, A, H)) :-
    exclude(has_name(N), Os0, Os).

has_name(N, obj(N, _, _, _, _)).

%!  world_update_object(+W0, +Name, :Update, -W) is det.
%
%   Replaces object Name by call(Update, Obj0, Obj), keeping its place in
%   the listing order.
world_update_object(w(Os0, A, H), N, G, w(Os, A, H)) :-
    maplist(update_named(N, G), Os0, Os).

update_named(N, G, Obj0, Obj) :-
    (   Obj0 = obj(N, _, _, _, _)
    ->  call(G, Obj0, Obj)
    ;   Obj = Obj0
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Geometry.  A box is box(X0,X1,Y0,Y1,Z0,Z1).
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

object_box(obj(_, Loc, Ori, Feat, _), Box) :-
    box_at(Feat, Ori, Loc, Box).

world_object_box(W, N, Box) :-
    world_object(W, N, Loc, Ori, Feat),
    box_at(Feat, Ori, Loc, Box).

%!  box_at(+Feat, +Ori, +Loc, -Box) is det.
box_at([L,Wd,H], [_,Roll,_], [X,Y,Z], box(X0,X1,Y0,Y1,Z,Z1)) :-
    (   quarter_turn(Roll) -> DX = Wd, DY = L ; DX = L, DY = Wd ),
    X0 is X - DX/2, X1 is X + DX/2,
    Y0 is Y - DY/2, Y1 is Y + DY/2,
    Z1 is Z + H.

quarter_turn(Roll) :-
    R is abs(Roll) - 180*floor(abs(Roll)/180),
    abs(R - 90) < 1.0e-6.

%!  boxes_overlap(+B1, +B2) is semidet.  Positive volume in common.
boxes_overlap(box(A0,A1,B0,B1,C0,C1), box(D0,D1,E0,E1,F0,F1)) :-
    eps(E),
    min(A1,D1) - max(A0,D0) > E,
    min(B1,E1) - max(B0,E0) > E,
    min(C1,F1) - max(C0,F0) > E.

%!  footprints_overlap(+B1, +B2) is semidet.  Positive area in common (XY).
footprints_overlap(box(A0,A1,B0,B1,_,_), box(D0,D1,E0,E1,_,_)) :-
    eps(E),
    min(A1,D1) - max(A0,D0) > E,
    min(B1,E1) - max(B0,E0) > E.

point_in_footprint([X,Y|_], box(X0,X1,Y0,Y1,_,_)) :-
    eps(E),
    X >= X0 - E, X =< X1 + E,
    Y >= Y0 - E, Y =< Y1 + E.

%!  world_point_occupant(+W, +Point, +Exclude, -Name) is nondet.
%
%   Name is an object (other than Exclude) whose box holds Point: its
%   footprint contains (X,Y) and Z0 =< Z < Z1.  This is the thesis's
%   collision test at a drop point ("part3 found at [8,0,0]").
world_point_occupant(W, [X,Y,Z], Ex, N) :-
    eps(E),
    world_object(W, N, Loc, Ori, Feat),
    N \== Ex,
    box_at(Feat, Ori, Loc, Box),
    point_in_footprint([X,Y], Box),
    Box = box(_,_,_,_,Z0,Z1),
    Z >= Z0 - E, Z < Z1 - E.

%!  world_rests_on(+W, ?Top, ?Bottom) is nondet.
%
%   Top's bottom face lies on Bottom's top face, with area in common.
world_rests_on(W, T, B) :-
    world_object_box(W, T, BT),
    world_object_box(W, B, BB),
    T \== B,
    BT = box(_,_,_,_,ZT,_),
    BB = box(_,_,_,_,_,ZB),
    same_number(ZT, ZB),
    footprints_overlap(BT, BB).

%!  world_on_top_of(+W, +Name, -Tops) is det.  Objects resting on Name.
world_on_top_of(W, N, Tops) :-
    findall(T, world_rests_on(W, T, N), Tops).

%!  world_landing(+W, +Point, +Exclude, -Landing) is det.
%
%   Passive placement (§3.2.4).  An object Exclude of W, lowered at Point
%   from above (the arm always comes down from the safe height), comes to
%   rest on the highest top its footprint meets there, or on the table: it
%   is placed on top of what it finds, and never into it.  For anything
%   else (an empty gripper: a point) the thesis's test: Point climbs over
%   whatever holds it; a point in mid air falls to the highest top below
%   it, or to the table.
world_landing(W, [X,Y,Z0], Ex, [X,Y,Z]) :-
    (   world_object(W, Ex, _, Ori, Feat)
    ->  box_at(Feat, Ori, [X,Y,0], Box),
        footprint_tops(W, Box, Ex, 1.0e9, Z)
    ;   climb(W, [X,Y,Z0], Ex, Z1),
        world_support_level(W, [X,Y,Z1], Ex, Z)
    ).

climb(W, [X,Y,Z0], Ex, Z) :-
    (   world_point_occupant(W, [X,Y,Z0], Ex, N)
    ->  world_object_box(W, N, box(_,_,_,_,_,Top)),
        climb(W, [X,Y,Top], Ex, Z)
    ;   Z = Z0
    ).

%   The highest top, at or below Below, of the objects other than Ex whose
%   footprints share area with Box's; 0 (the table) if none.
footprint_tops(W, Box, Ex, Below, Z) :-
    eps(E),
    findall(Top,
            ( world_object_box(W, N, B), N \== Ex,
              footprints_overlap(Box, B),
              B = box(_,_,_,_,_,Top), Top =< Below + E ),
            Tops),
    max_list([0|Tops], Z).

%!  world_rest_level(+W, +Name, -Z) is det.
%
%   Where object Name, let go where it is, comes to rest: the highest top
%   at or below its bottom that its footprint meets, or the table.
world_rest_level(W, N, Z) :-
    world_object_box(W, N, Box),
    Box = box(_,_,_,_,Z0,_),
    footprint_tops(W, Box, N, Z0, Z).

%!  world_support_level(+W, +Point, +Exclude, -Z) is det.
%
%   The highest object top at or below Point whose footprint holds (X,Y),
%   or 0 (the table).
world_support_level(W, [X,Y,Z0], Ex, Z) :-
    eps(E),
    findall(Top,
            ( world_object(W, N, Loc, Ori, Feat), N \== Ex,
              box_at(Feat, Ori, Loc, Box),
              point_in_footprint([X,Y], Box),
              Box = box(_,_,_,_,_,Top), Top =< Z0 + E ),
            Tops),
    max_list([0|Tops], Z).

%!  world_box_offenders(+W, +Box, +Exclude, -Names) is det.
%
%   The objects that make Box an unsafe place: those sharing volume with
%   it; beyond the first, those its bottom face would rest on; and those
%   whose bottom face its top would touch (an object rests on the table or
%   on exactly one object, so nothing may slide under an overhang).
world_box_offenders(W, Box, Ex, Names) :-
    Box = box(_,_,_,_,Z,_),
    findall(N, ( world_object_box(W, N, B), N \== Ex, boxes_overlap(Box, B) ), Overlap),
    findall(N, ( world_object_box(W, N, B), N \== Ex,
                 B = box(_,_,_,_,_,Top), same_number(Top, Z),
                 footprints_overlap(Box, B) ), Supports),
    (   Supports = [_|Extra] -> true ; Extra = [] ),
    Box = box(_,_,_,_,_,Top0),
    findall(N, ( world_object_box(W, N, B), N \== Ex,
                 B = box(_,_,_,_,Bottom,_), same_number(Bottom, Top0),
                 footprints_overlap(Box, B) ), Above),
    append([Overlap, Extra, Above], Names0),
    list_to_set(Names0, Names).

%!  world_box_free(+W, +Box, +Exclude) is semidet.
world_box_free(W, Box, Ex) :-
    world_box_offenders(W, Box, Ex, []).

%!  world_column_offenders(+W, +Box, +Exclude, -Names) is det.
%
%   The objects in the way of Box coming down from above: those whose
%   footprint shares area with Box's and whose top is above Box's bottom
%   (they share its volume, or stand over it in its column).
world_column_offenders(W, Box, Ex, Names) :-
    eps(E),
    Box = box(_,_,_,_,Z,_),
    findall(N, ( world_object_box(W, N, B), N \== Ex,
                 footprints_overlap(Box, B),
                 B = box(_,_,_,_,_,Top), Top > Z + E ), Names).

%!  world_centre_supported(+W, +Name) is semidet.
%
%   Name stands on the table, or its centre is over the footprint of an
%   object it rests on (it would not tip over an edge).
world_centre_supported(W, N) :-
    world_object(W, N, [X,Y,Z], _, _),
    (   same_number(Z, 0)
    ->  true
    ;   world_rests_on(W, N, S),
        world_object_box(W, S, B),
        point_in_footprint([X,Y], B)
    ->  true
    ).

%!  world_problem(+W, -Why) is semidet.
%
%   W is not a physical cell, because of Why: two objects share volume
%   (overlap(A,B)), an object not in the gripper is above the table with
%   nothing under it (floats(O)), or the held object is away from the arm
%   (held_away(O)).  The rules of world files (worldfile.pl).
world_problem(W, Why) :-
    problem_among(W, all, Why).

%!  world_problem_of(+W, +Names, -Why) is semidet.
%
%   world_problem/2's rules, for the problems Names are in: an overlap
%   with one of them, one of them floating, the held one away from the
%   arm.  On a world that had no problem before a change to Names, and
%   that holds what meets their footprints, it finds what world_problem/2
%   would on the whole world (the planner's fasten asks its local world).
world_problem_of(W, Names, Why) :-
    problem_among(W, Names, Why).

%   The rules once, for the objects Among (a list, or all).
problem_among(W, Among, Why) :-
    world_held(W, H),
    (   world_object_box(W, A, BA), world_object_box(W, B, BB), A @< B,
        once(( among(Among, A) ; among(Among, B) )),
        boxes_overlap(BA, BB)
    ->  Why = overlap(A, B)
    ;   world_object(W, O, [_,_,Z], _, _), O \== H, among(Among, O),
        \+ same_number(Z, 0), \+ world_rests_on(W, O, _)
    ->  Why = floats(O)
    ;   H \== nothing, among(Among, H), world_object(W, H, L, _, _),
        \+ ( world_arm(W, AL, _), same_point(L, AL) )
    ->  Why = held_away(H)
    ).

among(all, _) :- !.
among(Names, N) :- memberchk(N, Names).

%!  world_max_top(+W, +Exclude, -Top) is det.
world_max_top(W, Ex, Top) :-
    findall(T, ( world_object_box(W, N, box(_,_,_,_,_,T)), N \== Ex ), Ts),
    max_list([0|Ts], Top).

%!  world_melt(+W0, +Part, +Into, -W) is det.
%
%   fasten: Part becomes part of Into.  Part leaves the world; Into keeps
%   its place and grip width, and grows: its height is the sum of both,
%   its length and width the larger of each (Appendix A: [1,1,1] with
%   [1.5,1.5,1.5] gives [1.5,1.5,2.5]).
world_melt(W0, P, Into, W) :-
    world_object(W0, P, _, _, [L1,W1,H1]),
    world_remove_object(W0, P, W1_),
    world_update_object(W1_, Into, grow([L1,W1,H1]), W).

grow([L1,W1,H1], obj(N, Loc, Ori, [L0,W0,H0], A), obj(N, Loc, Ori, [L,Wd,H], A)) :-
    L is max(L0, L1), Wd is max(W0, W1), H is H0 + H1.

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The "NearBy" spot of §3.2.4 / Appendix F.

   When the object whose top is being cleared (Cleared) stands in the
   collide stack, putting the offending object (Moved) on that stack would
   only put it back on top.  The thesis places it "just outside of the
   collision range" of Cleared, "near the X axis".  The rule that yields
   Appendix F's [3.75,4.25,0] for part1 next to part2 at [2,5,0]:

       X = Xc + s * ((Lc + Lm)/2 + 0.5)    s = +1 towards the middle of the
                                            cell (X = 8), else -1
       Y = Yc - sign(Yc) * Wc/2             half of Cleared's width towards
                                            the X axis
       Z = 0                                on the table

   2 + (1.5 + 1)/2 + 0.5 = 3.75;  5 - 1.5/2 = 4.25.  The thesis's spot
   overlaps part3 by 0.25 in; safePlacement(yes) moves such spots to a
   free one (planner.pl).
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  ring_point(+Centre, -XY) is nondet.
%
%   Points around Centre [X0,Y0|_] on rings of 0.25 in out to 12 in,
%   nearest first (Centre itself, then 8 points on the first ring, 4K on
%   ring K), rounded to 0.01 in: the order in which the planner and
%   Pragma try spots for a part.
ring_point([X0,Y0|_], [X,Y]) :-
    between(0, 48, K), Rad is K*0.25,
    ( K =:= 0 -> NA = 1 ; NA is max(8, 4*K) ),
    between(1, NA, I),
    A is 2*pi*I/NA,
    X is round((X0 + Rad*cos(A))*100)/100,
    Y is round((Y0 + Rad*sin(A))*100)/100.

%!  nearby_spot(+W, +Cleared, +Moved, -Spot) is det.
nearby_spot(W, Cleared, Moved, [X,Y,0]) :-
    world_object(W, Cleared, [Xc,Yc,_], _, [Lc,Wc,_]),
    world_object(W, Moved, _, _, [Lm,_,_]),
    (   Xc =< 8 -> S = 1 ; S = -1 ),
    X is Xc + S*((Lc + Lm)/2 + 0.5),
    (   Yc > 0 -> Y is Yc - Wc/2
    ;   Yc < 0 -> Y is Yc + Wc/2
    ;   Y = Yc
    ).

%!  same_number(+A, +B) is semidet.
same_number(A, B) :-
    eps(E),
    abs(A - B) =< E.

same_point(P1, P2) :-
    maplist(same_number, P1, P2).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   What may enter the world: names, numbers and their ranges.  Every
   boundary (tasks, insert/3, world files) checks with these, so a NaN, an
   infinity or a 1e308 never reaches the arithmetic above.
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  finite_number(@X) is semidet.  An integer, or a float that is neither
%   NaN nor an infinity.
finite_number(X) :-
    (   integer(X) -> true
    ;   float(X), X =:= X, abs(X) =< 1.7976931348623157e308
    ).

%!  world_keyword(?Atom) is nondet.
%
%   Atoms the planner gives a meaning of its own where a part's name may
%   stand: `nothing` is what an empty gripper holds (holding(nothing),
%   "Released Object: nothing"); `none` is Pragma's "no part" (the
%   discourse's "it" before any part was named).
world_keyword(nothing).
world_keyword(none).

%!  world_name_problem(+Name, -Why) is semidet.
%
%   Name cannot name a part, because of Why (the end of a sentence that
%   starts with the name).  A name is a non-empty atom that is not a
%   keyword, with no control characters (newlines, tabs: they would break
%   the lines of the report, of world files and of MOVES.MIC) and no
%   spaces at either end (it would print like another name).  Spaces
%   inside a name are allowed: 'My Part' works everywhere (quoted in
%   Prolog and in the English shell).
world_name_problem(N, Why) :-
    (   \+ atom(N)
    ->  format(atom(Why), "~q is not a name (a part's name is an atom)", [N])
    ;   N == ''
    ->  Why = 'the empty name cannot name a part'
    ;   world_keyword(N)
    ->  keyword_sense(N, Sense),
        format(atom(Why), "~w is a keyword of the planner (~w), not a name for a part", [N, Sense])
    ;   sub_atom(N, _, 1, _, C), char_code(C, K), ( K < 32 ; K =:= 127 )
    ->  format(atom(Why), "~q cannot name a part: a name has no control characters (newlines, tabs)", [N])
    ;   ( sub_atom(N, 0, 1, _, ' ') ; sub_atom(N, _, 1, 0, ' ') )
    ->  format(atom(Why), "~q cannot name a part: a name does not begin or end with a space", [N])
    ).

keyword_sense(nothing, 'what an empty gripper holds').
keyword_sense(none, 'no part at all').

%   Cell bounds for parts (in): the work space of §3.2.1 lies well inside.
cell_xy(100).
cell_z(100).

%!  world_point_problem(+Point, -Why) is semidet.
%
%   The simple range check of §3.2.1 on an arm point p(X,Y,Z,P,R,G):
%   below the table, gripper 0..3 in, roll +-360, pitch +-90, too close to
%   the body, behind the base, beyond the reach of the two 7 in links.
%   Total on any finite numbers (no overflow), and refuses the others.
world_point_problem(p(X,Y,Z,P,R,G), Why) :-
    (   \+ ( finite_number(X), finite_number(Y), finite_number(Z),
             finite_number(P), finite_number(R), finite_number(G) )
    ->  Why = 'not a point of finite numbers'
    ;   Z < -1.0e-6             -> Why = 'below the table'
    ;   G < -1.0e-6             -> Why = 'beyond the gripper range (0 to 3 in)'
    ;   G > 3 + 1.0e-6          -> Why = 'beyond the gripper range (0 to 3 in)'
    ;   abs(R) > 360 + 1.0e-6   -> Why = 'beyond the roll range (+-360 degrees)'
    ;   abs(P) > 90 + 1.0e-6    -> Why = 'beyond the pitch range (+-90 degrees)'
    ;   ( abs(X) > 1000 ; abs(Y) > 1000 ; abs(Z) > 1000 )   % the arithmetic below is not needed
    ->  (   X < -1.0e-6 -> Why = 'beyond the base range (+-90 degrees)' ; Why = 'beyond reach' )
    ;   sqrt(X*X + Y*Y) < 2.25  -> Why = 'too close to the body'
    ;   X < -1.0e-6             -> Why = 'beyond the base range (+-90 degrees)'
    ;   Rr is sqrt(X*X + Y*Y),
        Pr is P*pi/180,
        R0 is Rr - 3.8*cos(Pr), Z0 is Z - 3.8*sin(Pr) - 7.625,
        sqrt(R0*R0 + Z0*Z0) > 14 + 1.0e-9
    ->  Why = 'beyond reach'
    ).


%!  world_loc_problem(+Loc, -Why) is semidet.
%
%   A part's location: three finite numbers, |X| and |Y| at most 100 in,
%   Z from 0 (the table) to 100 in.
world_loc_problem(L, Why) :-
    (   triple_problem(L, "~q is not a location [X,Y,Z] of numbers",
                       "~w is not a location: its coordinates must be finite numbers", Why)
    ->  true
    ;   L = [X,Y,Z], cell_xy(XY), cell_z(ZM),
        (   Z < -1.0e-6 -> Part = 'below the table'
        ;   ( abs(X) > XY ; abs(Y) > XY ; Z > ZM ) -> Part = 'outside the cell (|X| and |Y| at most 100 in, Z at most 100 in)'
        )
    ->  display_arg(L, LT), format(atom(Why), "~w is ~w", [LT, Part])
    ).

%!  world_ori_problem(+Ori, -Why) is semidet.
%
%   A part's orientation [Pitch,Roll,Grip], the arm's pose when it grips
%   the part: pitch +-90 degrees, roll +-360 degrees, grip 0..3 in.
world_ori_problem(O, Why) :-
    (   triple_problem(O, "~q is not an orientation [Pitch,Roll,Grip] of numbers",
                       "~w is not an orientation: its values must be finite numbers", Why)
    ->  true
    ;   O = [P,R,G],
        (   abs(P) > 90 + 1.0e-6 -> Part = 'beyond the pitch range (+-90 degrees)'
        ;   abs(R) > 360 + 1.0e-6 -> Part = 'beyond the roll range (+-360 degrees)'
        ;   ( G < -1.0e-6 ; G > 3 + 1.0e-6 ) -> Part = 'beyond the gripper range (0 to 3 in)'
        )
    ->  display_arg(O, OT), format(atom(Why), "orientation ~w is ~w", [OT, Part])
    ).

%!  world_feat_problem(+Feat, -Why) is semidet.
%
%   A part's dimensions [L,W,H]: finite numbers from 0.01 in (what
%   MOVES.MIC can tell apart) to 100 in.
world_feat_problem(F, Why) :-
    (   triple_problem(F, "~q are not features [L,W,H] of numbers",
                       "~w are not features: dimensions must be finite numbers", Why)
    ->  true
    ;   member(V, F), ( V < 0.01 ; V > 100 )
    ->  display_arg(F, FT),
        format(atom(Why), "~w are not features: dimensions are 0.01 to 100 in", [FT])
    ).

%   triple_problem(+T, +NotNumbers, +NotFinite, -Why) is semidet.
%
%   What every triple of the world (location, orientation, features) is
%   checked for first: three numbers (else NotNumbers, a format of the
%   term as written), all finite (else NotFinite, of the triple as shown).
triple_problem(T, NotNumbers, _, Why) :-
    \+ ( is_list(T), length(T, 3), maplist(number, T) ), !,
    format(atom(Why), NotNumbers, [T]).
triple_problem(T, _, NotFinite, Why) :-
    \+ maplist(finite_number, T),
    display_arg(T, TT),
    format(atom(Why), NotFinite, [TT]).

%!  world_attr_value_problem(+Value, -Why) is semidet.
%
%   An attribute's value is an atom (spaces and all: 'dark red') or a
%   finite number.
world_attr_value_problem(V, Why) :-
    (   atom(V) -> fail
    ;   number(V) -> \+ finite_number(V), num_text(V, VT), format(atom(Why), "~w is not a finite number", [VT])
    ;   copy_term(V, V1), numbervars(V1, 0, _),
        format(atom(Why), "~W is not an attribute value (an atom such as red or 'dark red', or a number)",
               [V1, [quoted(true), numbervars(true)]])
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Which boxes meet: a hierarchical grid, for world files of thousands of
   parts (checking every pair is quadratic; the old check, with a lookup
   per pair, cubic).

   Every box, grown by a margin far above eps, gets a level: the smallest
   k with S0*2^k >= its largest extent, S0 the smallest box's.  It is
   entered into the cells of side S0*2^k it meets (at most 2 an axis), at
   its own level and at every coarser level some box lives on.  Two boxes
   that meet share a cell at the coarser one's level, where that one is
   "native": so, cell by cell, each native is tested against every other
   box there.  A pair is kept only in the cell holding the low corner of
   the two boxes' intersection, so each is found once.  The cost grows
   with the number of boxes and of levels in use, not with their square.
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  boxes_contact_pairs(+IBoxes, -Pairs) is det.
%
%   IBoxes is a list of I-box(X0,X1,Y0,Y1,Z0,Z1) with distinct integers I;
%   Pairs the sorted list of I-J, I < J, whose boxes, each grown by 1e-5
%   in, intersect: every pair that shares volume, rests one on the other
%   or touches is in it (and pairs closer than 2e-5 in: test them).
boxes_contact_pairs([], []) :- !.
boxes_contact_pairs(IBoxes, Pairs) :-
    length(IBoxes, N),
    functor(Ids, ids, N), functor(GBs, gbs, N),
    grow_all(IBoxes, 1, 1.0e-5, Ids, GBs, 1.0e300, S00),
    S0 is max(S00, 1.0e-4),
    functor(Lvs, lvs, N),
    levels(1, N, S0, GBs, Lvs, Ks0), sort(Ks0, Ks),
    entries(1, N, S0, Ks, GBs, Lvs, Entries, []),
    msort(Entries, Sorted),
    group_cells(Sorted, S0, GBs, Ids, Pairs0, []),
    sort(Pairs0, Pairs).

grow_all([], _, _, _, _, S, S).
grow_all([I-box(X0,X1,Y0,Y1,Z0,Z1)|Bs], P, G, Ids, GBs, S0, S) :-
    A0 is X0 - G, A1 is X1 + G, B0 is Y0 - G, B1 is Y1 + G, C0 is Z0 - G, C1 is Z1 + G,
    E is max(A1 - A0, max(B1 - B0, C1 - C0)),
    arg(P, Ids, I), arg(P, GBs, b(A0,A1,B0,B1,C0,C1,E)),
    S1 is min(S0, E), P1 is P + 1,
    grow_all(Bs, P1, G, Ids, GBs, S1, S).

levels(P, N, _, _, _, []) :- P > N, !.
levels(P, N, S0, GBs, Lvs, [K|Ks]) :-
    arg(P, GBs, b(_,_,_,_,_,_,E)),
    R is E / S0,
    (   R =< 1
    ->  K = 0
    ;   K0 is max(0, ceiling(log(R)/log(2)) - 1),
        smallest_level(K0, S0, E, K)
    ),
    arg(P, Lvs, K),
    P1 is P + 1,
    levels(P1, N, S0, GBs, Lvs, Ks).

smallest_level(K0, S0, E, K) :-
    (   S0 * 2**K0 >= E -> K = K0 ; K1 is K0 + 1, smallest_level(K1, S0, E, K) ).

%   Entries c(Level,IX,IY,IZ)-Native-P, Native n (the box's own level) or o.
entries(P, N, _, _, _, _, E, E) :- P > N, !.
entries(P, N, S0, Ks, GBs, Lvs, E0, E) :-
    arg(P, GBs, B), arg(P, Lvs, KB),
    level_entries(Ks, KB, S0, P, B, E0, E1),
    P1 is P + 1,
    entries(P1, N, S0, Ks, GBs, Lvs, E1, E).

level_entries([], _, _, _, _, E, E).
level_entries([K|Ks], KB, S0, P, B, E0, E) :-
    (   K < KB
    ->  E1 = E0
    ;   S is S0 * 2**K,
        ( K =:= KB -> Nat = n ; Nat = o ),
        B = b(A0,A1,B0,B1,C0,C1,_),
        IX0 is floor(A0/S), IX1 is floor(A1/S),
        IY0 is floor(B0/S), IY1 is floor(B1/S),
        IZ0 is floor(C0/S), IZ1 is floor(C1/S),
        cells_x(IX0, IX1, IY0, IY1, IZ0, IZ1, K, Nat, P, E0, E1)
    ),
    level_entries(Ks, KB, S0, P, B, E1, E).

cells_x(X, X1, Y0, Y1, Z0, Z1, K, N, P, E0, E) :-
    (   X > X1 -> E = E0
    ;   cells_y(Y0, Y1, X, Z0, Z1, K, N, P, E0, E1),
        X2 is X + 1, cells_x(X2, X1, Y0, Y1, Z0, Z1, K, N, P, E1, E)
    ).
cells_y(Y, Y1, X, Z0, Z1, K, N, P, E0, E) :-
    (   Y > Y1 -> E = E0
    ;   cells_z(Z0, Z1, X, Y, K, N, P, E0, E1),
        Y2 is Y + 1, cells_y(Y2, Y1, X, Z0, Z1, K, N, P, E1, E)
    ).
cells_z(Z, Z1, X, Y, K, N, P, E0, E) :-
    (   Z > Z1 -> E = E0
    ;   E0 = [c(K,X,Y,Z)-N-P|E1],
        Z2 is Z + 1, cells_z(Z2, Z1, X, Y, K, N, P, E1, E)
    ).

%   Sorted entries Cell-Native-P: natives (n) come before others (o).
group_cells([], _, _, _, Ps, Ps).
group_cells([C-N-P|Es], S0, GBs, Ids, Ps0, Ps) :-
    take_cell(Es, C, n, Ns0, Os, Rest),
    (   N == n -> Ns = [P|Ns0], Os1 = Os ; Ns = Ns0, Os1 = [P|Os] ),
    C = c(K,_,_,_), S is S0 * 2**K,
    native_pairs(Ns, Os1, C, S, GBs, Ids, Ps0, Ps1),
    group_cells(Rest, S0, GBs, Ids, Ps1, Ps).

take_cell([C1-N-P|Es], C, _, Ns, Os, Rest) :- C1 == C, !,
    (   N == n -> Ns = [P|Ns1], Os = Os1 ; Ns = Ns1, Os = [P|Os1] ),
    take_cell(Es, C, N, Ns1, Os1, Rest).
take_cell(Rest, _, _, [], [], Rest).

native_pairs([], _, _, _, _, _, Ps, Ps).
native_pairs([P|Ns], Os, C, S, GBs, Ids, Ps0, Ps) :-
    arg(P, GBs, BP),
    test_with(Ns, P, BP, C, S, GBs, Ids, Ps0, Ps1),
    test_with(Os, P, BP, C, S, GBs, Ids, Ps1, Ps2),
    native_pairs(Ns, Os, C, S, GBs, Ids, Ps2, Ps).

test_with([], _, _, _, _, _, _, Ps, Ps).
test_with([Q|Qs], P, BP, C, S, GBs, Ids, Ps0, Ps) :-
    arg(Q, GBs, BQ),
    (   meet_here(BP, BQ, C, S)
    ->  arg(P, Ids, I), arg(Q, Ids, J),
        ( I < J -> Ps0 = [I-J|Ps1] ; Ps0 = [J-I|Ps1] )
    ;   Ps1 = Ps0
    ),
    test_with(Qs, P, BP, C, S, GBs, Ids, Ps1, Ps).

%   The grown boxes intersect, and the low corner of the intersection is
%   in cell C (of side S): the one cell where this pair is kept.
meet_here(b(A0,A1,B0,B1,C0,C1,_), b(D0,D1,E0,E1,F0,F1,_), c(_,IX,IY,IZ), S) :-
    LX is max(A0, D0), LX =< min(A1, D1),
    LY is max(B0, E0), LY =< min(B1, E1),
    LZ is max(C0, F0), LZ =< min(C1, F1),
    floor(LX/S) =:= IX, floor(LY/S) =:= IY, floor(LZ/S) =:= IZ.
