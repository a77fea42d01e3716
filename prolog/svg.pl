/*  svg.pl -- pictures of the cell without a browser: a top and a side view in SVG.

    world_svg/3 draws a world term (world.pl) and the arm's links
    (robot:robot_links/2) as one SVG document, as text; nothing here does
    I/O, so the same picture serves GET /cell.svg, the planner's
    world(svg(File)) and the English shell's "draw the world in cell.svg".

    The frame is the planner's (docs/web.md): inches, x forward from the
    base axis, y to the robot's left, z up from the table top.  Both views
    put x to the right at the same scale, svg_scale/1 user units (px) to
    the inch, with a grid line every inch and a number every two:

      top view   looking down on the table: x to the right, y (the robot's
                 left) up the page;
      side view  looking from the robot's right: x to the right, z up, y
                 into the page.

    Every part is its box (world.pl's box_at/4, so a roll of 90 swaps its
    length and width): the footprint in the top view, the profile in the
    side view, filled with its colour attribute (an SVG colour name when
    the attribute is one, grey otherwise) and labelled with its name.  The
    clear and collide stack spots (the planner's clear_stack/1 and
    collide_stack/1: planner.pl is loaded first) are marked; the arm is
    drawn from its links: the base, the column to the shoulder, the upper
    arm, the forearm, the hand and the two fingers; the part the gripper
    holds is drawn where the world has it, at the fingers, and labelled as
    held.  The time is linear in the parts (2,000 parts: about 0.3 s).

    For tests and for the web page, the drawing says where things are:
    the root carries data-scale (px per inch); each view (g.view, id top
    or side) carries data-ox and data-oy, the page point of the frame's
    origin; a part's shapes carry data-name, its box in data-box
    (x0 x1 y0 y1 z0 z1) and class "part" (and "held"); each arm line has
    class "link" and data-link naming the link.  Every text from a user
    (part names, attribute values) is escaped.
*/

:- module(svg,
          [ world_svg/3,                  % +World, +Links, -Text
            cell_svg/1,                   % -Text
            world_cell_svg/2,             % +World, -Text
            svg_scale/1                   % -PxPerInch
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled, for this file (issue 11)
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(error)).
:- use_module(world).
:- use_module(render, [num_text/2, list_text/2]).
:- use_module(robot, [robot_available/0, robot_links/2]).

%!  svg_scale(-PxPerInch) is det.  The pictures' scale: user units per inch.
svg_scale(20).

margin(48).            % px around each view, for the ticks and the titles
gap(40).               % px between the two views
foot(64).              % px under the views, for the legend

%!  world_svg(+World, +Links, -Text) is det.
%
%   Text (a string) is the SVG document of World with the arm drawn from
%   Links, a links/8 term of robot:robot_links/2, or `none` when the arm's
%   position is unknown (or it cannot be drawn), which the picture says.
world_svg(W, Links, Text) :-
    must_be_world(W),
    must_be_links(Links),
    svg_scale(S),
    extents(W, Links, Ext),
    Ext = ext(X0, X1, Y0, Y1, Z0, Z1),
    margin(M), gap(G), foot(F),
    TW is (X1 - X0) * S, TH is (Y1 - Y0) * S, SH is (Z1 - Z0) * S,
    Width is 2*M + TW + G + 2*M + TW,
    Height is 2*M + max(TH, SH) + F,
    TOx is M - X0*S, TOy is M + Y1*S,                 % the top view's origin
    SOx is 2*M + TW + G + M - X0*S, SOy is M + Z1*S,  % the side view's
    V1 = view(top, TOx, TOy, S, Ext),
    V2 = view(side, SOx, SOy, S, Ext),
    phrase(document(W, Links, V1, V2, Width, Height), Parts),
    atomic_list_concat(Parts, Text0),
    atom_string(Text0, Text).

%!  cell_svg(-Text) is det.
%
%   The picture of the current world (planner:current_world/1), the arm
%   drawn at the world's arm point by CALC's forward kinematics; without
%   CALC, or with the position unknown, the arm is not drawn and the
%   picture says why.
cell_svg(Text) :-
    planner:current_world(W),
    world_cell_svg(W, Text).

%!  world_cell_svg(+World, -Text) is det.
%
%   The picture of World with its arm drawn as cell_svg/1 draws it (the
%   web view's GET /cell.svg).
world_cell_svg(W, Text) :-
    world_links(W, Links),
    world_svg(W, Links, Text).

world_links(W, Links) :-
    (   world_arm(W, [X,Y,Z], [P,R,G]),
        catch(( robot_available,
                robot_links(p(X,Y,Z,P,R,G), L) ), _, fail),
        L = links(_,_,_,_,_,_,_,_)
    ->  Links = L
    ;   Links = none
    ).

must_be_world(W) :-
    (   W = w(Os, _, _), is_list(Os) -> true ; type_error(world, W) ).

must_be_links(none) :- !.
must_be_links(L) :-
    (   L = links(A, B, C, D, E, F1, F2, G), number(G),
        maplist(is_point, [A, B, C, D, E, F1, F2])
    ->  true
    ;   type_error('links/8 or none', L)
    ).

is_point([X,Y,Z]) :- number(X), number(Y), number(Z).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   What the views cover: whole inches around everything drawn
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

extents(W, Links, ext(X0, X1, Y0, Y1, Z0, Z1)) :-
    findall(P, drawn_point(W, Links, P), Ps),
    foldl([[X,Y,Z], e(A0,A1,B0,B1,C0,C1), e(A2,A3,B2,B3,C2,C3)]>>(
              A2 is min(A0, X), A3 is max(A1, X),
              B2 is min(B0, Y), B3 is max(B1, Y),
              C2 is min(C0, Z), C3 is max(C1, Z)),
          Ps, e(-3, 14, -8, 8, 0, 14), e(XA, XB, YA, YB, ZA, ZB)),
    X0 is floor(XA) - 1, X1 is ceiling(XB) + 1,
    Y0 is floor(YA) - 1, Y1 is ceiling(YB) + 1,
    Z0 is floor(ZA) - 1, Z1 is ceiling(ZB) + 1.

drawn_point(w(Os, _, _), _, P) :-
    member(O, Os),
    object_box(O, box(X0, X1, Y0, Y1, Z0, Z1)),
    member(P, [[X0,Y0,Z0], [X1,Y1,Z1]]).
drawn_point(_, _, [X,Y,0]) :- stack_spot(_, [X0,Y0,_]), member(D, [-1, 1]), X is X0 + D, Y is Y0 + D.
drawn_point(_, links(B, S, E, Wr, T, F1, F2, _), P) :- member(P, [B, S, E, Wr, T, F1, F2]).

%   The planner's stack spots (planner.pl, §3.2.4).
stack_spot(clear, P) :- planner:clear_stack(P).
stack_spot(collide, P) :- planner:collide_stack(P).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The document
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

document(W, Links, V1, V2, Width, Height) -->
    { svg_scale(S), n(Width, WT), n(Height, HT) },
    [ '<?xml version="1.0" encoding="UTF-8"?>\n',
      '<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="', WT,
      '" height="', HT, '" viewBox="0 0 ', WT, ' ', HT, '" data-scale="', S,
      '" font-family="sans-serif" font-size="11">\n',
      '<title>The RVG work cell: top view and side view, in inches</title>\n',
      '<rect class="background" x="0" y="0" width="', WT, '" height="', HT, '" fill="white"/>\n' ],
    view(W, Links, V1),
    view(W, Links, V2),
    legend(W, Links, Height),
    [ '</svg>\n' ].

legend(W, Links, Height) -->
    { svg_scale(S), margin(M), foot(F),
      Y1 is Height - F + 28, Y2 is Y1 + 16, Y3 is Y2 + 16,
      n(Y1, Y1T), n(Y2, Y2T), n(Y3, Y3T),
      world_held(W, H),
      (   Links == none
      ->  (   world_arm_known(W)
          ->  ArmT = 'The arm is not drawn: CALC (calc/calc.so) is not available or rejects the arm''s point.'
          ;   ArmT = 'The arm is not drawn: its position is unknown.'
          )
      ;   world_arm(W, L, _), list_text(L, LT),
          (   H == nothing -> HeldT = '; the gripper is empty'
          ;   format(atom(HeldT), "; the gripper holds ~w", [H])
          ),
          format(atom(ArmT), "The arm's tool point is at ~w~w.", [LT, HeldT])
      ),
      esc(ArmT, ArmE) },
    [ '<g class="legend">\n',
      '<text class="scale" x="', M, '" y="', Y1T, '">Scale: ', S,
      ' px = 1 inch; grid lines 1 inch apart, numbered in inches. ',
      'x is forward from the base, y is the robot&#39;s left, z is up from the table.</text>\n',
      '<text x="', M, '" y="', Y2T, '">', ArmE, '</text>\n',
      '<text x="', M, '" y="', Y3T, '">Stack spots: clear stack (parts put aside while the gripper is freed), ',
      'collide stack (parts cleared away).</text>\n',
      '</g>\n' ].

view(W, Links, V) -->
    { V = view(Kind, Ox, Oy, _, _), n(Ox, OxT), n(Oy, OyT), view_title(Kind, Title) },
    [ '<g class="view" id="', Kind, '" data-ox="', OxT, '" data-oy="', OyT, '">\n' ],
    frame(V, Title),
    grid(V),
    stacks(V),
    { W = w(Os0, _, Held), view_order(Kind, Os0, Os) },
    parts(Os, Held, V),
    arm(Links, V),
    [ '</g>\n' ].

view_title(top, 'Top view'-'looking down: x forward (to the right), y the robot''s left (up the page)').
view_title(side, 'Side view'-'from the robot''s right: x forward (to the right), z up, y into the page').

%   Painter's order: the top view from the lowest part up, the side view
%   from the farthest (largest y) part to the nearest.
view_order(top, Os0, Os) :-
    map_list_to_pairs([O, K]>>object_box(O, box(_,_,_,_,K,_)), Os0, Ps),
    keysort(Ps, Sorted), pairs_values(Sorted, Os).
view_order(side, Os0, Os) :-
    map_list_to_pairs([O, K]>>( object_box(O, box(_,_,Y0,Y1,_,_)), K is -(Y0+Y1) ), Os0, Ps),
    keysort(Ps, Sorted), pairs_values(Sorted, Os).

%   The view's border and title.
frame(V, Title) -->
    { V = view(Kind, _, _, _, ext(X0, X1, Y0, Y1, Z0, Z1)),
      (   Kind == top -> page(V, [X0, Y1, 0], [PX0, PY0]), page(V, [X1, Y0, 0], [PX1, PY1])
      ;   page(V, [X0, 0, Z1], [PX0, PY0]), page(V, [X1, 0, Z0], [PX1, PY1])
      ),
      Wd is PX1 - PX0, Ht is PY1 - PY0, TY is PY0 - 30, SY is PY0 - 16,
      maplist(n, [PX0, PY0, Wd, Ht, TY, SY], [A, B, C, D, E, F]),
      Title = Head-Sub, esc(Head, HeadE), esc(Sub, SubE) },
    [ '<rect class="frame" x="', A, '" y="', B, '" width="', C, '" height="', D,
      '" fill="#fbfbf7" stroke="#888"/>\n',
      '<text class="view-title" x="', A, '" y="', E, '" font-size="13" font-weight="bold">', HeadE, '</text>\n',
      '<text class="view-subtitle" x="', A, '" y="', F, '" font-size="10" fill="#333">', SubE, '</text>\n' ],
    left_marker(V).

%   Which way is the robot's left, written on the picture.
left_marker(V) -->
    { V = view(top, _, _, S, ext(X0, _, _, Y1, _, _)), !,
      page(V, [X0, Y1, 0], [PX, PY]),
      X is PX + 0.6*S, YA is PY + 14, YB is PY + 40, maplist(n, [X, YA, YB], [XT, YAT, YBT]) },
    [ '<g class="left-marker"><line x1="', XT, '" y1="', YBT, '" x2="', XT, '" y2="', YAT,
      '" stroke="black" stroke-width="1.5"/>',
      '<text x="', XT, '" y="', YAT, '" dx="4" dy="8">+y: the robot&#39;s left</text></g>\n' ].
left_marker(V) -->
    { V = view(side, _, _, _, ext(_, X1, _, _, _, Z1)), page(V, [X1, 0, Z1], [PX, PY]),
      X is PX - 8, Y is PY + 14, n(X, XT), n(Y, YT) },
    [ '<text class="left-marker" x="', XT, '" y="', YT,
      '" text-anchor="end">the robot&#39;s left is into the page (+y)</text>\n' ].

%   The grid: a line every inch, a number every two inches, the axes
%   (x = 0, y = 0, the table z = 0) darker.
grid(V) -->
    { V = view(Kind, _, _, _, ext(X0, X1, Y0, Y1, Z0, Z1)),
      ( Kind == top -> A0 = Y0, A1 = Y1, Axis = y ; A0 = Z0, A1 = Z1, Axis = z ) },
    [ '<g class="grid" stroke="#ddd" stroke-width="0.5">\n' ],
    x_lines(X0, X1, A0, A1, V),
    v_lines(A0, A1, X0, X1, V),
    [ '</g>\n' ],
    axis_names(V, Axis).

x_lines(X, X1, _, _, _) --> { X > X1 }, !.
x_lines(X, X1, A0, A1, V) -->
    { V = view(Kind, _, _, _, _),
      ( Kind == top -> page(V, [X, A0, 0], [PX, PY0]), page(V, [X, A1, 0], [_, PY1])
      ; page(V, [X, 0, A0], [PX, PY0]), page(V, [X, 0, A1], [_, PY1]) ),
      maplist(n, [PX, PY0, PY1], [XT, Y0T, Y1T]),
      ( X =:= 0 -> St = ' stroke="#888" stroke-width="1"' ; St = '' ),
      TY is PY0 + 14, n(TY, TYT) },
    [ '<line class="grid-x" data-in="', X, '" x1="', XT, '" y1="', Y0T, '" x2="', XT, '" y2="', Y1T, '"', St, '/>\n' ],
    (   { X mod 2 =:= 0 }
    ->  [ '<text class="tick" data-axis="x" data-in="', X, '" x="', XT, '" y="', TYT,
          '" text-anchor="middle" stroke="none" fill="#444">', X, '</text>\n' ]
    ;   []
    ),
    { X2 is X + 1 },
    x_lines(X2, X1, A0, A1, V).

v_lines(A, A1, _, _, _) --> { A > A1 }, !.
v_lines(A, A1, X0, X1, V) -->
    { V = view(Kind, _, _, _, _),
      ( Kind == top -> page(V, [X0, A, 0], [PX0, PY]), page(V, [X1, A, 0], [PX1, _]), Ax = y
      ; page(V, [X0, 0, A], [PX0, PY]), page(V, [X1, 0, A], [PX1, _]), Ax = z ),
      maplist(n, [PX0, PX1, PY], [X0T, X1T, YT]),
      ( A =:= 0 -> St = ' stroke="#888" stroke-width="1"' ; St = '' ),
      TX is PX0 - 5, TY is PY + 4, n(TX, TXT), n(TY, TYT) },
    [ '<line class="grid-', Ax, '" data-in="', A, '" x1="', X0T, '" y1="', YT, '" x2="', X1T, '" y2="', YT, '"', St, '/>\n' ],
    (   { A mod 2 =:= 0 }
    ->  [ '<text class="tick" data-axis="', Ax, '" data-in="', A, '" x="', TXT, '" y="', TYT,
          '" text-anchor="end" stroke="none" fill="#444">', A, '</text>\n' ]
    ;   []
    ),
    { A2 is A + 1 },
    v_lines(A2, A1, X0, X1, V).

axis_names(V, Axis) -->
    { V = view(_, _, _, _, ext(X0, X1, _, _, _, _)), margin(M),
      V = view(Kind, _, _, _, ext(_, _, Y0, Y1, Z0, Z1)),
      ( Kind == top -> page(V, [X1, Y0, 0], [PX, PY]), page(V, [X0, Y1, 0], [QX, QY])
      ; page(V, [X1, 0, Z0], [PX, PY]), page(V, [X0, 0, Z1], [QX, QY]) ),
      XX is PX, XY is PY + 30, YX is QX - M + 6, YY is QY - 4,
      maplist(n, [XX, XY, YX, YY], [A, B, C, D]),
      ( Axis == y -> AT = 'y (in), left' ; AT = 'z (in), up' ) },
    [ '<text class="axis-name" x="', A, '" y="', B, '" text-anchor="end">x (in), forward</text>\n',
      '<text class="axis-name" x="', C, '" y="', D, '">', AT, '</text>\n' ].

%   The clear and collide stacks: a dashed ring (top) or mark (side) at
%   each spot.
stacks(V) -->
    { findall(K-P, stack_spot(K, P), KPs) },
    stack_marks(KPs, V).

stack_marks([], _) --> [].
stack_marks([K-[X,Y,Z]|KPs], V) -->
    { V = view(Kind, _, _, S, _), page(V, [X, Y, Z], [PX, PY]),
      R is 0.9*S, maplist(n, [PX, PY, R, X, Y, Z], [PXT, PYT, RT, XT, YT, ZT]),
      (   Kind == top
      ->  format(atom(Label), "~w stack", [K]), LY is PY + R + 12, LX = PX, Anchor = middle
      ;   format(atom(Label), "~w stack (y ~w)", [K, YT]), LY is PY + 14,
          ( K == clear -> LX is PX - 9, Anchor = end ; LX is PX + 9, Anchor = start )
      ),
      n(LY, LYT), n(LX, LXT) },
    [ '<g class="stack" data-stack="', K, '" data-at="', XT, ' ', YT, ' ', ZT, '">' ],
    (   { Kind == top }
    ->  [ '<circle cx="', PXT, '" cy="', PYT, '" r="', RT,
          '" fill="none" stroke="#777" stroke-dasharray="4 3"/>',
          '<line x1="', PXT, '" y1="', PYT, '" x2="', PXT, '" y2="', PYT,
          '" stroke="#777" stroke-width="3" stroke-linecap="round"/>' ]
    ;   { TX0 is PX - 6, TX1 is PX + 6, TY is PY + 8, maplist(n, [TX0, TX1, TY], [A, B, C]) },
        [ '<path d="M', PXT, ' ', PYT, ' L', A, ' ', C, ' L', B, ' ', C, ' Z" fill="#777"/>' ]
    ),
    [ '<text x="', LXT, '" y="', LYT, '" text-anchor="', Anchor, '" fill="#555" font-size="10">', Label, '</text></g>\n' ],
    stack_marks(KPs, V).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Parts
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

parts([], _, _) --> [].
parts([O|Os], Held, V) --> part(O, Held, V), parts(Os, Held, V).

part(Obj, HeldName, V) -->
    { object_box(Obj, Box), Box = box(X0, X1, Y0, Y1, Z0, Z1),
      Obj = obj(N, Loc, [_, Roll, _], [L, Wd, H], As),
      V = view(Kind, _, _, _, _),
      (   Kind == top -> page(V, [X0, Y1, 0], [PX, PY]), page(V, [X1, Y0, 0], [QX, QY])
      ;   page(V, [X0, 0, Z1], [PX, PY]), page(V, [X1, 0, Z0], [QX, QY])
      ),
      Wp is QX - PX, Hp is QY - PY, CX is (PX + QX)/2, CY is (PY + QY)/2 + 4,
      maplist(n, [PX, PY, Wp, Hp, CX, CY], [A, B, C, D, E, F]),
      maplist(n, [X0, X1, Y0, Y1, Z0, Z1], BTs), atomic_list_concat(BTs, ' ', BoxT),
      (   memberchk(colour-Col, As) -> true ; Col = none ),
      fill(Col, Fill),
      (   HeldName == N -> Cls = 'part held', Stroke = '#d00', Held = ' (held)' ; Cls = part, Stroke = '#222', Held = '' ),
      list_text(Loc, LocT), maplist(num_text, [L, Wd, H, Roll], [LT, WT, HT, RT]),
      (   Col == none -> ColT = 'no colour' ; format(atom(ColT), "~w", [Col]) ),
      format(atom(Tip), "~w~w: ~w, ~w x ~w x ~w in, roll ~w, at ~w", [N, Held, ColT, LT, WT, HT, RT, LocT]),
      format(atom(Label), "~w~w", [N, Held]),
      maplist(esc, [N, ColT, Tip, Label], [NE, ColE, TipE, LabelE]) },
    [ '<g class="', Cls, '" data-name="', NE, '" data-box="', BoxT, '" data-colour="', ColE, '">',
      '<title>', TipE, '</title>',
      '<rect class="', Cls, '" data-name="', NE, '" x="', A, '" y="', B, '" width="', C, '" height="', D,
      '" fill="', Fill, '" fill-opacity="0.85" stroke="', Stroke, '" stroke-width="1.2"/>',
      '<text class="label" data-name="', NE, '" x="', E, '" y="', F,
      '" text-anchor="middle" font-size="10" fill="black" stroke="white" stroke-width="2.5" paint-order="stroke">',
      LabelE, '</text></g>\n' ].

%   An SVG colour for an attribute value: its own name when it is one of
%   the usual colour names (in lower case), else grey.
fill(Col, Fill) :-
    (   atom(Col), downcase_atom(Col, C0), atomic_list_concat(Ws, ' ', C0), atomic_list_concat(Ws, C),
        svg_colour(C)
    ->  Fill = C
    ;   Fill = '#b0b0b0'
    ).

svg_colour(C) :-
    memberchk(C, [red, green, blue, yellow, white, black, orange, purple, violet, pink, brown,
                  grey, gray, cyan, magenta, lime, navy, teal, maroon, olive, silver, gold,
                  beige, tan, khaki, indigo, turquoise, coral, salmon, crimson, ivory,
                  darkred, darkgreen, darkblue, lightblue, lightgreen, lightgrey, lightgray,
                  darkgrey, darkgray, skyblue]).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The arm
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

arm(none, _) --> !, [].
arm(links(B, Sh, E, Wr, T, F1, F2, _), V) -->
    { V = view(Kind, _, _, S, _),
      palm(Wr, T, P), finger_root(F1, T, P, R1), finger_root(F2, T, P, R2),
      BR is 1.2*S, page(V, B, [BX, BY]) },
    [ '<g class="arm" stroke-linecap="round">\n' ],
    (   { Kind == top }
    ->  { maplist(n, [BX, BY, BR], [A, C, D]) },
        [ '<circle class="link" data-link="base" cx="', A, '" cy="', C, '" r="', D,
          '" fill="#999" fill-opacity="0.6" stroke="#333"/>\n' ]
    ;   { X0 is BX - BR, Y0 is BY - 0.8*S, Wd is 2*BR, H is 0.8*S,
          maplist(n, [X0, Y0, Wd, H], [A, C, D, F]) },
        [ '<rect class="link" data-link="base" x="', A, '" y="', C, '" width="', D, '" height="', F,
          '" fill="#999" stroke="#333"/>\n' ]
    ),
    seg(column, B, Sh, 7, '#555', V),
    seg(upper_arm, Sh, E, 6, '#666', V),
    seg(forearm, E, Wr, 5, '#777', V),
    seg(hand, Wr, P, 5, '#444', V),
    seg(palm, R1, R2, 3, '#444', V),
    seg(finger1, R1, F1, 2.5, '#222', V),
    seg(finger2, R2, F2, 2.5, '#222', V),
    joints([Sh, E, Wr], V),
    [ '</g>\n' ].

%   Where the fingers start: a third of the hand back from the tip.
palm([WX,WY,WZ], [TX,TY,TZ], [PX,PY,PZ]) :-
    PX is TX - (TX-WX)/3, PY is TY - (TY-WY)/3, PZ is TZ - (TZ-WZ)/3.
finger_root([FX,FY,FZ], [TX,TY,TZ], [PX,PY,PZ], [RX,RY,RZ]) :-
    RX is FX + PX - TX, RY is FY + PY - TY, RZ is FZ + PZ - TZ.

seg(Name, A, B, Wd, Col, V) -->
    { page(V, A, [X1, Y1]), page(V, B, [X2, Y2]),
      maplist(n, [X1, Y1, X2, Y2], [A1, B1, A2, B2]) },
    [ '<line class="link" data-link="', Name, '" x1="', A1, '" y1="', B1, '" x2="', A2, '" y2="', B2,
      '" stroke="', Col, '" stroke-width="', Wd, '"/>\n' ].

joints([], _) --> [].
joints([P|Ps], V) -->
    { page(V, P, [X, Y]), maplist(n, [X, Y], [A, B]) },
    [ '<circle class="joint" cx="', A, '" cy="', B, '" r="3" fill="white" stroke="#333"/>\n' ],
    joints(Ps, V).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Page coordinates, numbers, escaping
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   The page point of a point of the cell in a view.
page(view(top, Ox, Oy, S, _), [X, Y, _], [PX, PY]) :- PX is Ox + X*S, PY is Oy - Y*S.
page(view(side, Ox, Oy, S, _), [X, _, Z], [PX, PY]) :- PX is Ox + X*S, PY is Oy - Z*S.

%   A page coordinate: at most three decimals, no trailing zeros.
n(V, T) :-
    R is round(V * 1000) / 1000,
    (   R =:= truncate(R) -> I is truncate(R), atom_number(T, I)
    ;   format(atom(T0), "~3f", [R]),
        atom_codes(T0, Cs0), reverse(Cs0, Rs0),
        drop_zeros(Rs0, Rs), reverse(Rs, Cs), atom_codes(T, Cs)
    ).

drop_zeros([0'0|Cs0], Cs) :- !, drop_zeros(Cs0, Cs).
drop_zeros(Cs, Cs).

%   esc(+Term, -Atom): the text of Term with & < > " ' escaped, and any
%   character XML 1.0 cannot hold (control characters but tab, newline
%   and return) written as U+FFFD.
esc(T, E) :-
    format(atom(A), "~w", [T]), atom_codes(A, Cs0),
    phrase(esc_codes(Cs0), Out), atom_codes(E, Out).

esc_codes([]) --> [].
esc_codes([C|Cs]) --> esc_code(C), esc_codes(Cs).

esc_code(0'&) --> !, `&amp;`.
esc_code(0'<) --> !, `&lt;`.
esc_code(0'>) --> !, `&gt;`.
esc_code(0'") --> !, `&quot;`.
esc_code(0'') --> !, `&#39;`.
esc_code(C) --> { xml_char(C) }, !, [C].
esc_code(_) --> [0xFFFD].

xml_char(C) :-
    (   C >= 0x20, C =< 0xD7FF -> true
    ;   memberchk(C, [0x9, 0xA, 0xD]) -> true
    ;   C >= 0xE000, C =< 0xFFFD -> true
    ;   C >= 0x10000, C =< 0x10FFFF
    ).
