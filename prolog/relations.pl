/*  relations.pl -- places and comparisons between parts, as pure relations.

    Pragma's "left of", "near", "bigger than", "the tallest" are defined
    here once, on the planner's world term (world.pl), so that a question
    ("what is to the left of part3?") and a command ("put part1 next to
    part3") mean the same thing, and so that the definitions can be tested
    without the parser, the planner or the arm.

    Places are in the robot's frame, as seen by the robot: x points
    forward from the base, y to the robot's left.  So

        A above B        A is up B's pile: on B, or on a part on B ...
        A left_of B      A's footprint lies wholly on B's +y side
        A right_of B     ... on B's -y side
        A behind B       ... on B's far side (+x, away from the robot)
        A in_front_of B  ... on B's near side (-x, between B and the robot)
        A next_to B      the footprints are at most 1 in apart (touching
                         counts), and neither part stands on the other
        A near B         the footprints are at most 3 in apart, not stacked

    The sides are strict half-planes with a tolerance (touching counts);
    A behind B says nothing about A's y.  A part in the gripper is nowhere
    on the table, so it is in none of these relations.

    Comparisons use a part's features [L,W,H] (rotation does not change
    them): size is the volume L*W*H, height H, width the smaller of L and
    W, length the larger.  "As tall as" is equal height (to 1e-6 in).
*/

:- module(relations,
          [ place_relation/1,             % ?Rel
            pile_relation/1,              % ?Rel
            comparison/3,                 % ?Rel, ?Measure, ?Order
            measure/4,                    % +W, +Measure, +Name, -Value
            relation_holds/4,             % +W, +Rel, +A, +B
            superlative/5,                % +W, +Measure, +Dir, +Names, -Best
            place_spot/6                  % +W, +Rel, +Moved, +Ref, :Reach, -Spot
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled, for this file (issue 11)
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(error)).
:- use_module(world).

:- meta_predicate place_spot(+, +, +, +, 1, -).

%!  place_relation(?Rel) is nondet.  The places of the module header.
place_relation(left_of).
place_relation(right_of).
place_relation(behind).
place_relation(in_front_of).
place_relation(next_to).
place_relation(near).

%!  pile_relation(?Rel) is nondet.
%
%   above: A is somewhere up B's pile (on B, or on a part that is on B
%   ...); the planner's on/2 is the direct case.
pile_relation(above).

%!  comparison(?Rel, ?Measure, ?Order) is nondet.
%
%   Rel compares Measure: Order is `>` (bigger), `<` (smaller) or `=`.
comparison(bigger_than,   size,   >).
comparison(smaller_than,  size,   <).
comparison(taller_than,   height, >).
comparison(shorter_than,  height, <).
comparison(wider_than,    width,  >).
comparison(narrower_than, width,  <).
comparison(longer_than,   length, >).
comparison(as_big_as,     size,   =).
comparison(as_tall_as,    height, =).
comparison(as_wide_as,    width,  =).

%!  measure(+W, +Measure, +Name, -Value) is semidet.
measure(W, M, N, V) :-
    world_object(W, N, _, _, [L,Wd,H]), !,
    measure_(M, L, Wd, H, V).

measure_(size, L, W, H, V)   :- V is L*W*H.
measure_(height, _, _, H, H).
measure_(width, L, W, _, V)  :- V is min(L, W).
measure_(length, L, W, _, V) :- V is max(L, W).

%!  relation_holds(+W, +Rel, +A, +B) is semidet.
%
%   A and B are distinct parts of W and A stands in Rel to B (a place or
%   a comparison).
relation_holds(W, Rel, A, B) :-
    must_be(atom, Rel),
    A \== B,
    (   comparison(Rel, M, Ord)
    ->  measure(W, M, A, VA), measure(W, M, B, VB),
        compare_measure(Ord, VA, VB)
    ;   pile_relation(Rel)
    ->  \+ world_held(W, A), stacked(W, A, B)
    ;   place_relation(Rel)
    ->  \+ world_held(W, A), \+ world_held(W, B),
        world_object_box(W, A, BA), world_object_box(W, B, BB),
        place_holds(Rel, W, A, B, BA, BB)
    ),
    !.

compare_measure(=, A, B) :- abs(A - B) =< 1.0e-6.
compare_measure(>, A, B) :- A - B > 1.0e-6.
compare_measure(<, A, B) :- B - A > 1.0e-6.

tol(1.0e-6).

place_holds(left_of, _, _, _, box(_,_,Y0,_,_,_), box(_,_,_,Y1,_,_)) :- tol(E), Y0 >= Y1 - E.
place_holds(right_of, _, _, _, box(_,_,_,Y1,_,_), box(_,_,Y0,_,_,_)) :- tol(E), Y1 =< Y0 + E.
place_holds(behind, _, _, _, box(X0,_,_,_,_,_), box(_,X1,_,_,_,_)) :- tol(E), X0 >= X1 - E.
place_holds(in_front_of, _, _, _, box(_,X1,_,_,_,_), box(X0,_,_,_,_,_)) :- tol(E), X1 =< X0 + E.
place_holds(next_to, W, A, B, BA, BB) :- apart(W, A, B, BA, BB, 1).
place_holds(near, W, A, B, BA, BB) :- apart(W, A, B, BA, BB, 3).

%   Footprints at most Max apart, and not one part on the other's pile.
apart(W, A, B, BA, BB, Max) :-
    gap(BA, BB, G), G =< Max + 1.0e-6,
    \+ footprints_overlap(BA, BB),
    \+ stacked(W, A, B), \+ stacked(W, B, A).

stacked(W, A, B) :- world_rests_on(W, A, B), !.
stacked(W, A, B) :- world_rests_on(W, A, C), C \== B, stacked(W, C, B).

%   The distance between two footprints (0 when they touch or overlap).
gap(box(A0,A1,B0,B1,_,_), box(C0,C1,D0,D1,_,_), G) :-
    DX is max(0, max(C0 - A1, A0 - C1)),
    DY is max(0, max(D0 - B1, B0 - D1)),
    G is sqrt(DX*DX + DY*DY).

%!  superlative(+W, +Measure, +Dir, +Names, -Best) is det.
%
%   Best is the list of Names with the largest (Dir = max) or smallest
%   (Dir = min) Measure; several when they tie, [] for no Names.
superlative(_, _, _, [], []) :- !.
superlative(W, M, Dir, Ns, Best) :-
    must_be(oneof([max, min]), Dir),
    maplist([N, V-N]>>measure(W, M, N, V), Ns, Ps),
    pairs_keys(Ps, Vs),
    (   Dir == max -> max_list(Vs, V0) ; min_list(Vs, V0) ),
    findall(N, ( member(V-N, Ps), abs(V - V0) =< 1.0e-6 ), Best).

%!  place_spot(+W, +Rel, +Moved, +Ref, :Reach, -Spot) is semidet.
%
%   Spot [X,Y,0] is a place on the table for Moved, as it stands now
%   (its features and roll), that leaves it in Rel to Ref (a part), or
%   anywhere free when Ref is `table` (Rel is then ignored): its
%   footprint touches no other part and call(Reach, Spot) succeeds (the
%   caller's reach check).  Spots are tried on rings of 0.25 in around
%   the ideal one (for left_of: beside Ref, 0.5 in to its left; for the
%   table: where Moved's footprint is now), nearest first; fails when no
%   spot within 12 in will do.
place_spot(W, Rel, Moved, Ref, Reach, Spot) :-
    world_object(W, Moved, _, Ori, Feat),
    ideal_spot(W, Rel, Moved, Ref, Feat, Ori, Ideal),
    ring_point(Ideal, [X,Y]),
    box_at(Feat, Ori, [X,Y,0], Box),
    \+ ( world_object_box(W, N, B), N \== Moved, footprints_overlap(Box, B) ),
    spot_relation_holds(W, Rel, Moved, Ref, [X,Y,0]),
    call(Reach, [X,Y,0]),
    !,
    Spot = [X,Y,0].

ideal_spot(W, _, Moved, table, _, _, [X,Y]) :- !,
    world_object(W, Moved, [X,Y,_], _, _).
ideal_spot(W, Rel, _, Ref, Feat, Ori, [X,Y]) :-
    world_object_box(W, Ref, box(X0,X1,Y0,Y1,_,_)),
    box_at(Feat, Ori, [0,0,0], box(A0,A1,B0,B1,_,_)),
    HX is (A1 - A0)/2, HY is (B1 - B0)/2,
    XC is (X0 + X1)/2, YC is (Y0 + Y1)/2,
    (   Rel == left_of     -> X = XC, Y is Y1 + HY + 0.5
    ;   Rel == right_of    -> X = XC, Y is Y0 - HY - 0.5
    ;   Rel == behind      -> X is X1 + HX + 0.5, Y = YC
    ;   Rel == in_front_of -> X is X0 - HX - 0.5, Y = YC
    ;   %   next_to, near: the side nearest the robot's middle line
        (   YC >= 0 -> X = XC, Y is Y0 - HY - 0.5
        ;   X = XC, Y is Y1 + HY + 0.5
        )
    ).

spot_relation_holds(_, _, _, table, _) :- !.
spot_relation_holds(W0, Rel, Moved, Ref, Spot) :-
    world_update_object(W0, Moved, [obj(N,_,O,F,As), obj(N,Spot,O,F,As)]>>true, W1),
    (   world_held(W1, Moved) -> world_set_held(W1, nothing, W) ; W = W1 ),
    relation_holds(W, Rel, Moved, Ref).
