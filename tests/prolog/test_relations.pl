/*  test_relations.pl -- places and comparisons (prolog/relations.pl), pure.

    Worlds are made here as terms, so each definition of docs/rvg.md
    "Places and comparisons" is checked on its own: the sides of the
    robot's frame with a rotated part, touching counts, stacked parts are
    not "next to" each other, the held part is nowhere on the table,
    measures from the features, ties in superlatives, and spots that are
    free, in the relation asked for and accepted by the reach check.
*/
:- module(test_relations, []).
:- use_module(library(plunit)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module('../../prolog/world').
:- use_module('../../prolog/relations').

obj(N, L, R, F, obj(N, L, [-90,R,1], F, [])).

%   b: a 4x2 block turned a quarter (footprint 2 along x, 4 along y) at
%   [8,0,0]; l just left of it (touching); r right; f in front; k behind;
%   s stacked on b; a far away.
world(w(Os, arm([5,0,0],[-90,0,0]), nothing)) :-
    maplist([N-L-R-F, O]>>obj(N, L, R, F, O),
            [ b-[8,0,0]-90-[4,2,1], l-[8,2.5,0]-0-[1,1,1], r-[8,-4,0]-0-[1,1,1],
              f-[6,0,0]-0-[1,1,1], k-[10,0,0]-0-[1,1,2], s-[8,0,1]-0-[1,1,1],
              a-[3,9,0]-0-[2,2,2] ], Os).

holds(Rel, A, B) :- world(W), relation_holds(W, Rel, A, B).

:- begin_tests(relations).

test(sides_of_a_turned_block) :-
    holds(left_of, l, b), holds(right_of, r, b),
    holds(in_front_of, f, b), holds(behind, k, b),
    \+ holds(left_of, r, b), \+ holds(right_of, l, b),
    \+ holds(behind, f, b), \+ holds(in_front_of, k, b).
test(touching_counts_as_beside) :-
    holds(left_of, l, b), holds(next_to, l, b), holds(next_to, b, l).
test(stacked_parts_are_not_next_to_each_other) :-
    \+ holds(next_to, s, b), \+ holds(near, b, s).
test(near_is_wider_than_next_to) :-
    \+ holds(next_to, r, b),              % 1.5 in from b
    holds(near, r, b), \+ holds(near, a, b).
test(nothing_relates_to_itself) :-
    \+ holds(near, b, b), \+ holds(as_tall_as, b, b).
test(the_held_part_is_nowhere_on_the_table) :-
    world(W0), world_set_held(W0, l, W),
    \+ relation_holds(W, left_of, l, b), \+ relation_holds(W, next_to, b, l).
test(measures_from_features) :-
    world(W),
    measure(W, size, b, 8), measure(W, height, b, 1),
    measure(W, width, b, 2), measure(W, length, b, 4).
test(comparisons) :-
    holds(bigger_than, b, l), holds(smaller_than, l, b),
    holds(taller_than, k, b), holds(as_tall_as, l, b),
    holds(wider_than, b, l), holds(narrower_than, l, a),
    \+ holds(bigger_than, l, s), holds(as_big_as, l, s).
test(superlatives_and_ties) :-
    world(W),
    superlative(W, size, max, [b,l,k,a], [b, a]),
    superlative(W, height, max, [b,l,k,a], [k, a]),
    superlative(W, size, min, [b,l,k], [l]),
    superlative(W, size, min, [], []).
test(spot_is_free_in_the_relation_and_reachable) :-
    world(W0),
    forall(member(Rel, [left_of, right_of, behind, in_front_of, next_to, near]),
           ( place_spot(W0, Rel, a, b, [_]>>true, Spot),
             world_update_object(W0, a, [obj(N,_,O,F,As), obj(N,Spot,O,F,As)]>>true, W),
             relation_holds(W, Rel, a, b),
             world_object_box(W, a, BA),
             \+ ( world_object_box(W, N1, B1), N1 \== a, footprints_overlap(BA, B1) ) )).
test(spot_honours_the_reach_check) :-
    world(W),
    place_spot(W, left_of, a, b, [_]>>true, S1),
    place_spot(W, left_of, a, b, [P]>>( P \== S1 ), S2),
    S1 \== S2.
test(no_spot_when_nothing_is_reachable, [fail]) :-
    world(W), place_spot(W, left_of, a, b, [_]>>fail, _).
test(table_spot_is_free) :-
    world(W), place_spot(W, on, s, table, [_]>>true, [X,Y,0]),
    box_at([1,1,1], [-90,0,1], [X,Y,0], Box),
    \+ ( world_object_box(W, N, B), N \== s, footprints_overlap(Box, B) ).

:- end_tests(relations).
