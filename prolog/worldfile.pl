/*  worldfile.pl -- world files: a cell described in the planner's own terms.

    A world file is a file of Prolog facts:

        loc(Obj, [X,Y,Z], [Pitch,Roll,Grip]).   where Obj stands
        feat(Obj, [L,W,H]).                      its dimensions (inches)
        arm([X,Y,Z], [Pitch,Roll,Grip]).         the arm (default: home)
        holding(Obj).  or  holding(nothing).     the gripper's contents
        attr(Obj, Key, Value).                   e.g. attr(part1, colour, red)

    It is read whole and checked before anything changes.  Each problem is
    reported once as FILE:LINE:COL: message (the line and column where the
    fact or the syntax error starts; FILE:0: for the file itself), and the
    load fails:

      - syntax errors, every one (reading goes on after each);
      - a fact that is not one of the five, or whose arguments are not
        what they must be: part names (world.pl, world_name_problem/2:
        non-empty atoms, not a keyword such as `nothing`; 'My Part' is a
        name), locations in the cell (finite, |X|,|Y| <= 100 in,
        0 <= Z <= 100 in), orientations in the arm's ranges (pitch +-90,
        roll +-360, grip 0..3 in), dimensions 0.01..100 in, an arm pose
        the arm can take (the planner's range check), attribute values
        that are atoms (spaces and all: 'dark red', or "dark red") or
        finite numbers;
      - a part with a loc but no feat (or the reverse), a second loc,
        feat, arm, holding, or a second attr of one key for one part;
      - two parts sharing volume, a part floating in the air, a held part
        away from the gripper, an attr for a part with no loc.

    The physical checks use a grid (world.pl, boxes_contact_pairs/2), not
    every pair: a world of 10,000 parts loads in well under 2 s.
*/

:- module(worldfile,
          [ worldfile_load/2,             % +File, -World
            worldfile_load/3,             % +File, +Options, -World
            worldfile_read/3,             % +File, -World, -Errors
            worldfile_read/4              % +File, +Options, -World, -Errors
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled, for this file (issue 11)
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(pairs)).
:- use_module(library(assoc)).
:- use_module(library(ordsets)).
:- use_module(world).
:- use_module(render).

%!  worldfile_load(+File, -W) is semidet.
%!  worldfile_load(+File, +Options, -W) is semidet.
%
%   Prints every problem found (to user_error) and fails if there is one.
%   Options as worldfile_read/4.
worldfile_load(File, W) :-
    worldfile_load(File, [], W).

worldfile_load(File, Opts, W) :-
    worldfile_read(File, Opts, W, Errs),
    (   Errs == []
    ->  true
    ;   forall(member(E, Errs), format(user_error, "~w~n", [E])),
        fail
    ).

%!  worldfile_read(+File, -W, -Errors) is det.
%!  worldfile_read(+File, +Options, -W, -Errors) is det.
%
%   Errors is a list of "FILE:LINE:COL: message" atoms, [] when W is good.
%   Options:
%     arm(Arm)        the arm is Arm (arm(Loc, Ori) or arm(unknown)), not
%                     what the file says: the connected arm (planner.pl);
%                     the file's arm/2 is still checked, then ignored
%     file_arm(FA)    FA is at(Line) for the file's arm/2, or none
worldfile_read(File, W, Errors) :-
    worldfile_read(File, [], W, Errors).

worldfile_read(File, Opts, W, Errors) :-
    (   file_problem(File, Why)
    ->  Facts = [], Errs = [e(0, 0, Why)]
    ;   catch(setup_call_cleanup(open(File, read, S, [encoding(utf8)]),
                                 read_facts(S, 1, Facts, Errs0),
                                 close(S)),
              E, ( io_text(E, T), Facts = [], Errs0 = [e(0, 0, T)] )),
        (   Errs0 == []
        ->  build(Facts, Opts, W, Errs)
        ;   Errs = Errs0
        )
    ),
    (   memberchk(file_arm(FA), Opts)
    ->  ( member(f(_, L, _, arm(_,_)), Facts) -> FA = at(L) ; FA = none )
    ;   true
    ),
    maplist(error_text(File), Errs, Errors).

error_text(File, e(0, _, M), T) :- !, format(atom(T), "~w:0: ~w", [File, M]).
error_text(File, e(L, C, M), T) :- format(atom(T), "~w:~w:~w: ~w", [File, L, C, M]).

%   The largest world file read: 32 MiB (10,000 parts take about 1 MB).
:- dynamic size_limit/1.
size_limit(33554432).

%   What keeps File from being read as a world file at all.
file_problem(File, Why) :-
    (   \+ atom(File), \+ string(File)
    ->  format(atom(Why), "~q is not a file name", [File])
    ;   exists_directory(File)
    ->  Why = 'is a directory, not a world file'
    ;   exists_file(File)
    ->  (   \+ access_file(File, read) -> Why = 'cannot be read (permission denied)'
        ;   size_file(File, Size), size_limit(Max), Size > Max
        ->  MiB is Max // 1048576,
            format(atom(Why), "is larger than ~d MiB, the limit for world files", [MiB])
        )
    ;   catch(size_file(File, _), _, fail)
    ->  Why = 'is not a regular file (a device, FIFO or socket)'
    ;   Why = 'no such file'
    ).

io_text(error(existence_error(_, _), _), 'no such file') :- !.
io_text(error(permission_error(_, _, _), _), 'cannot be read (permission denied)') :- !.
io_text(E, T) :-
    (   E = error(Formal, _) -> format(atom(T), "cannot be read: ~q", [Formal])
    ;   format(atom(T), "cannot be read: ~q", [E])
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Reading: every term with its line and column; a syntax error is
   reported and reading goes on after it (read_term/3 resynchronises at
   the end of the bad clause).
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

read_facts(S, Seq, Facts, Errs) :-
    catch(read_term(S, T, [term_position(P), syntax_errors(error), double_quotes(atom)]), E, true),
    (   nonvar(E)
    ->  syntax_error_text(E, Err),
        Errs = [Err|Errs1],
        read_facts(S, Seq, Facts, Errs1)
    ;   T == end_of_file
    ->  Facts = [], Errs = []
    ;   stream_position_data(line_count, P, Line),
        stream_position_data(line_position, P, LP), Col is LP + 1,
        (   fact_problem(T, Msg)
        ->  Facts = Facts1, Errs = [e(Line, Col, Msg)|Errs1]
        ;   Facts = [f(Seq, Line, Col, T)|Facts1], Errs = Errs1
        ),
        Seq1 is Seq + 1,
        read_facts(S, Seq1, Facts1, Errs1)
    ).

syntax_error_text(error(syntax_error(What), Ctx), e(Line, Col, M)) :- !,
    (   ( Ctx = stream(_, Line, LinePos, _) ; Ctx = file(_, Line, LinePos, _) )
    ->  Col is LinePos + 1
    ;   Line = '?', Col = '?'
    ),
    format(atom(M), "syntax error: ~w", [What]).
syntax_error_text(E, e('?', '?', M)) :-
    io_text(E, M).

numbers(L, N) :- is_list(L), length(L, N), maplist(number, L).

%!  fact_problem(+Term, -Message) is semidet.  What is wrong with one fact.
fact_problem(T, M) :-
    (   var(T)
    ->  M = 'a variable is not a fact'
    ;   fact_problem_(T, M0)
    ->  M = M0
    ;   known_fact(T)
    ->  fail
    ;   format(atom(M), "unknown fact ~q (expected loc/3, feat/2, arm/2, holding/1 or attr/3)", [T])
    ).

known_fact(loc(_,_,_)).
known_fact(feat(_,_)).
known_fact(arm(_,_)).
known_fact(holding(_)).
known_fact(attr(_,_,_)).

fact_problem_(loc(O, L, Ori), M) :-
    (   \+ ( atom(O), numbers(L, 3), numbers(Ori, 3) )
    ->  M = 'loc/3 wants loc(Name, [X,Y,Z], [Pitch,Roll,Grip]) with numbers'
    ;   world_name_problem(O, M)
    ->  true
    ;   world_loc_problem(L, Why)
    ->  format(atom(M), "loc of ~q: ~w", [O, Why])
    ;   world_ori_problem(Ori, Why)
    ->  format(atom(M), "loc of ~q: ~w", [O, Why])
    ).
fact_problem_(feat(O, F), M) :-
    (   \+ ( atom(O), numbers(F, 3), maplist(<(0), F) )
    ->  M = 'feat/2 wants feat(Name, [L,W,H]) with positive numbers'
    ;   world_name_problem(O, M)
    ->  true
    ;   world_feat_problem(F, Why)
    ->  format(atom(M), "feat of ~q: ~w", [O, Why])
    ).
fact_problem_(arm(L, Ori), M) :-
    (   \+ ( numbers(L, 3), numbers(Ori, 3) )
    ->  M = 'arm/2 wants arm([X,Y,Z], [Pitch,Roll,Grip]) with numbers'
    ;   L = [X,Y,Z], Ori = [P,R,G],
        world_point_problem(p(X,Y,Z,P,R,G), Why)
    ->  display_arg(L, LT), display_arg(Ori, OT),
        format(atom(M), "arm/2: the arm cannot be at ~w with ~w: ~w", [LT, OT, Why])
    ).
fact_problem_(holding(O), M) :-
    (   \+ atom(O)
    ->  M = 'holding/1 wants an object name or nothing'
    ;   O \== nothing, world_name_problem(O, M)
    ->  true
    ).
fact_problem_(attr(O, K, V), M) :-
    (   \+ ( atom(O), atom(K) )
    ->  M = 'attr/3 wants attr(Name, Key, Value)'
    ;   world_name_problem(O, M)
    ->  true
    ;   K == ''
    ->  format(atom(M), "attr of ~q: the empty key", [O])
    ;   var(V)
    ->  format(atom(M), "attr of ~q: ~w has no value (a variable)", [O, K])
    ;   world_attr_value_problem(V, Why)
    ->  format(atom(M), "attr of ~q: ~w", [O, Why])
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The cell: structure, then physics.  Everything is grouped by sorting
   (no pairwise scans), so a file of N facts costs N log N.
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

build(Facts, Opts, W, Errs) :-
    classify(Facts, Locs0, Feats0, Arms, Hs, Attrs0),
    keysort(Locs0, Locs), keysort(Feats0, Feats), keysort(Attrs0, Attrs),
    group_pairs_by_key(Locs, LocG), group_pairs_by_key(Feats, FeatG),
    group_pairs_by_key(Attrs, AttrG),
    dup_errors(LocG, loc, E1),
    dup_errors(FeatG, feat, E2),
    list_to_assoc(LocG, LocNames), list_to_assoc(FeatG, FeatNames),
    findall(e(L,C,M), ( member(O-[f(_,L,C,_)|_], LocG), \+ get_assoc(O, FeatNames, _),
                        format(atom(M), "~w has a loc/3 but no feat/2", [O]) ), E3),
    findall(e(L,C,M), ( member(O-[f(_,L,C,_)|_], FeatG), \+ get_assoc(O, LocNames, _),
                        format(atom(M), "~w has a feat/2 but no loc/3", [O]) ), E4),
    (   Arms = [_, f(_,L5,C5,_)|_] -> E5 = [e(L5, C5, 'a second arm/2 (the first is enough)')] ; E5 = [] ),
    (   Hs = [_, f(_,L6,C6,_)|_] -> E6 = [e(L6, C6, 'a second holding/1')] ; E6 = [] ),
    findall(e(L,C,M), ( member((O-K)-[f(_,L1,_,_)|Rest], AttrG),
                        member(f(_,L,C,_), Rest),
                        format(atom(M), "a second attr ~w for ~w (the first is on line ~w)", [K, O, L1]) ), E7a),
    sort_by_position(E7a, E7),
    append([E1,E2,E3,E4,E5,E6,E7], Errs0),
    (   Errs0 \== []
    ->  Errs = Errs0
    ;   objects(Locs0, FeatG, AttrG, Objs),
        (   memberchk(arm(Arm), Opts) -> true
        ;   Arms = [f(_,_,_,arm(AL,AO))|_] -> Arm = arm(AL, AO)
        ;   Arm = arm([5,0,0], [-90,0,0])
        ),
        (   Hs = [f(_,LH,CH,holding(H))|_], H \== nothing -> true ; H = nothing, LH = 0, CH = 0 ),
        W = w(Objs, Arm, H),
        physics_errors(W, Locs0, LH-CH, Attrs0, LocNames, Errs)
    ).

%   The facts by kind, each list in file order (one pass, no copies).
classify([], [], [], [], [], []).
classify([F|Fs], Ls, Fe, As, Hs, At) :-
    F = f(_,_,_,T),
    (   T = loc(O,_,_)  -> Ls = [O-F|Ls1], Fe = Fe1, As = As1, Hs = Hs1, At = At1
    ;   T = feat(O,_)   -> Fe = [O-F|Fe1], Ls = Ls1, As = As1, Hs = Hs1, At = At1
    ;   T = arm(_,_)    -> As = [F|As1], Ls = Ls1, Fe = Fe1, Hs = Hs1, At = At1
    ;   T = holding(_)  -> Hs = [F|Hs1], Ls = Ls1, Fe = Fe1, As = As1, At = At1
    ;   T = attr(O,K,_) -> At = [(O-K)-F|At1], Ls = Ls1, Fe = Fe1, As = As1, Hs = Hs1
    ),
    classify(Fs, Ls1, Fe1, As1, Hs1, At1).

dup_errors(Groups, What, Errs) :-
    findall(e(L,C,M),
            ( member(O-[_|Rest], Groups), member(f(_,L,C,_), Rest),
              format(atom(M), "a second ~w for ~w", [What, O]) ),
            Errs0),
    sort_by_position(Errs0, Errs).

sort_by_position(Es0, Es) :-
    map_list_to_pairs([e(L,C,_), L-C]>>true, Es0, Ps),
    keysort(Ps, Sorted), pairs_values(Sorted, Es).

%   Objects in the order of their loc facts, with their attributes in the
%   order of the file.
objects(Locs0, FeatG, AttrG, Objs) :-
    list_to_assoc(FeatG, FeatA),
    findall(Sq-(O-(K-V)),
            ( member((O-K)-[f(Sq,_,_,attr(_,_,V0))|_], AttrG), attr_value(V0, V) ),
            P0),
    keysort(P0, P), pairs_values(P, AKVs0),
    keysort(AKVs0, AKVs), group_pairs_by_key(AKVs, AttrsByName),
    list_to_assoc(AttrsByName, AttrA),
    findall(obj(O, Lo, Or, F, As),
            ( member(O-f(_,_,_,loc(O,Lo,Or)), Locs0),
              get_assoc(O, FeatA, [f(_,_,_,feat(_,F))|_]),
              ( get_assoc(O, AttrA, As) -> true ; As = [] ) ),
            Objs).

attr_value(V0, V) :- ( string(V0) -> atom_string(V, V0) ; V = V0 ).

physics_errors(W, Locs0, LH-CH, Attrs0, LocNames, Errs) :-
    world_held(W, H),
    (   H \== nothing, \+ world_object(W, H, _, _, _)
    ->  format(atom(M0), "holding(~w), but there is no such object", [H]), E0 = [e(LH, CH, M0)]
    ;   H \== nothing, \+ world_arm(W, _, _)
    ->  format(atom(M0), "holding(~w), but the arm's position is unknown", [H]), E0 = [e(LH, CH, M0)]
    ;   H \== nothing, world_object(W, H, L, _, _), world_arm(W, AL, _), \+ same_point(L, AL)
    ->  format(atom(M0), "holding(~w), but ~w is not at the arm's point", [H, H]), E0 = [e(LH, CH, M0)]
    ;   E0 = []
    ),
    W = w(Objs, _, _),
    %   Index i: the i-th object (the order of the loc facts).
    findall(I-Box, ( nth1(I, Objs, Obj), object_box(Obj, Box) ), IBoxes),
    boxes_contact_pairs(IBoxes, Pairs),
    list_to_assoc(IBoxes, BoxA),
    length(Objs, N),
    functor(ObjT, objs, N), fill_args(Objs, 1, ObjT),
    functor(PosT, pos, N), fill_positions(Objs, Locs0, PosT),
    findall(e(L,C,M),
            ( member(I-J, Pairs),
              get_assoc(I, BoxA, BI), get_assoc(J, BoxA, BJ),
              boxes_overlap(BI, BJ),
              arg(I, ObjT, obj(A,_,_,_,_)), arg(J, ObjT, obj(B,_,_,_,_)),
              arg(J, PosT, L-C),
              format(atom(M), "~w and ~w are in one place (their volumes overlap)", [A, B]) ),
            E1),
    functor(Supported, supported, N), supported_set(Pairs, BoxA, Supported),
    findall(e(L,C,M),
            ( between(1, N, I),
              arg(I, ObjT, obj(O, [X,Y,Z], _, _, _)),
              O \== H,
              \+ same_number(Z, 0),
              arg(I, Supported, Flag), Flag \== true,
              arg(I, PosT, L-C),
              format(atom(M), "~w floats in the air at ~w: nothing is under it", [O, [X,Y,Z]]) ),
            E2),
    findall(Sq-e(L,C,M),
            ( member((O-_)-f(Sq,L,C,_), Attrs0), \+ get_assoc(O, LocNames, _),
              format(atom(M), "attr/3 for ~w, which has no loc/3", [O]) ),
            E3p),
    keysort(E3p, E3s), pairs_values(E3s, E3),
    append([E0, E1, E2, E3], Errs).

fill_args([], _, _).
fill_args([O|Os], I, T) :- arg(I, T, O), I1 is I + 1, fill_args(Os, I1, T).

%   The position of each object's loc fact, by object index.
fill_positions(Objs, Locs0, PosT) :-
    findall(O-(L-C), member(O-f(_,L,C,_), Locs0), OPs0),
    keysort(OPs0, OPs), group_pairs_by_key(OPs, G), list_to_assoc(G, A),
    fill_positions_(Objs, 1, A, PosT).

fill_positions_([], _, _, _).
fill_positions_([obj(O,_,_,_,_)|Os], I, A, PosT) :-
    get_assoc(O, A, [P|_]), arg(I, PosT, P),
    I1 is I + 1,
    fill_positions_(Os, I1, A, PosT).

%   Marks (argument I = true) the objects whose bottom rests on another's
%   top, with area in common (world_rests_on/3), among the candidate pairs.
supported_set(Pairs, BoxA, Set) :-
    forall(( member(I-J, Pairs),
             get_assoc(I, BoxA, BI), get_assoc(J, BoxA, BJ),
             (   rests(BI, BJ), T = I
             ;   rests(BJ, BI), T = J
             ) ),
           nb_setarg(T, Set, true)).

rests(BT, BB) :-
    BT = box(_,_,_,_,ZT,_),
    BB = box(_,_,_,_,_,ZB),
    same_number(ZT, ZB),
    footprints_overlap(BT, BB).
