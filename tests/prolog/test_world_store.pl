/*  test_world_store.pl -- the current world as indexed facts (world_store.pl).

    The store is right when it is the world term by other means: it gives
    back the world it was given, it follows a change as world.pl's pure
    update would, and every question the planner asks of a local world
    (world_store_near/3) has the answer world.pl gives on the whole world.
    The worlds are random (seeded), denser than any appendix cell: parts of
    0.5 to 5 in, some turned a quarter, some stacked, on both sides of the
    2-inch grid lines, so that footprints span several cells.
*/
:- use_module(util).
:- use_module(library(random)).
:- use_module('../../prolog/world').
:- use_module('../../prolog/world_store').

sizes([0.5, 1, 1.5, 2, 3.5, 5]).

random_cell(N, W) :-
    numlist(1, N, Is),
    foldl(add_part, Is, w([], arm([5,0,5], [-90,0,3]), nothing), W).

add_part(I, W0, W) :-
    atom_concat(q, I, Name),
    sizes(Ss),
    random_member(L, Ss), random_member(Wd, Ss), random_member(H, [0.5, 1, 2]),
    random_member(Roll, [0, 90, 0, 0]),
    (   between(1, 40, _),
        (   random(R), R < 0.3, world_objects(W0, [_|_])
        ->  world_objects(W0, Ns), random_member(Base, Ns),
            world_object(W0, Base, [X,Y,_], _, _),
            world_object_box(W0, Base, box(_,_,_,_,_,Z))
        ;   random_between(-40, 40, XI), random_between(-40, 40, YI),
            X is XI/4, Y is YI/4, Z = 0
        ),
        box_at([L,Wd,H], [-90,Roll,1], [X,Y,Z], Box),
        world_box_free(W0, Box, Name),
        \+ ( Z =:= 0, world_object_box(W0, _, B2), footprints_overlap(Box, B2) )
    ->  world_add_object(W0, obj(Name, [X,Y,Z], [-90,Roll,1], [L,Wd,H], [k-I]), W)
    ;   W = W0
    ).

random_point([X,Y,Z]) :-
    random_between(-48, 48, XI), random_between(-48, 48, YI), random_between(0, 12, ZI),
    X is XI/4, Y is YI/4, Z is ZI/4.

near_object(O, W) :-
    world_store_object(O, L, Ori, F, _),
    box_at(F, Ori, L, Box),
    world_store_near([O], [Box], W).

%   Every local question about O and about points, on the local world and
%   on the whole one.
same_answers(W, O) :-
    near_object(O, WL),
    world_on_top_of(W, O, T), world_on_top_of(WL, O, TL), assertion(T == TL),
    findall(B, world_rests_on(W, O, B), Bs), findall(B, world_rests_on(WL, O, B), BLs),
    assertion(Bs == BLs),
    world_rest_level(W, O, Z), world_rest_level(WL, O, ZL), assertion(Z =:= ZL),
    world_object_box(W, O, Box),
    world_box_offenders(W, Box, O, Off), world_box_offenders(WL, Box, O, OffL),
    assertion(Off == OffL),
    random_point(P),
    world_object(W, O, _, Ori, F), box_at(F, Ori, P, BoxP),
    world_store_near([O], [BoxP], WP),
    world_landing(W, P, O, Land), world_landing(WP, P, O, LandL), assertion(Land == LandL),
    world_column_offenders(W, BoxP, O, C), world_column_offenders(WP, BoxP, O, CL),
    assertion(C == CL),
    world_store_near([], [P], WQ),
    findall(N, world_point_occupant(W, P, nothing, N), Occ),
    findall(N, world_point_occupant(WQ, P, nothing, N), OccL), assertion(Occ == OccL),
    world_landing(W, P, nothing, LandE), world_landing(WQ, P, nothing, LandEL),
    assertion(LandE == LandEL).

:- begin_tests(world_store, [setup(set_random(seed(11))), cleanup(initial)]).

test(gives_back_the_world_it_was_given) :-
    forall(between(1, 5, _),
           ( random_cell(40, W), world_store_set(W), world_store_world(W1), assertion(W1 == W) )),
    world_initial(W0), world_store_set(W0), world_store_world(W2), assertion(W2 == W0).

test(local_worlds_answer_as_the_whole_world) :-
    forall(between(1, 8, _),
           ( random_cell(50, W), world_store_set(W),
             world_objects(W, Ns),
             forall(member(O, Ns), same_answers(W, O)) )).

test(highest_top_as_world_max_top) :-
    forall(between(1, 8, _),
           ( random_cell(30, W), world_store_set(W),
             world_max_top(W, nothing, T), world_store_max_top(nothing, TS), assertion(T =:= TS),
             world_objects(W, [O|_]),
             world_max_top(W, O, TO), world_store_max_top(O, TSO), assertion(TO =:= TSO) )).

%   Moves, grips, releases, renames and removals, each done to the store
%   and by world.pl's pure updates to the term: the same world after each.
test(follows_changes_as_the_pure_updates) :-
    random_cell(30, W0), world_store_set(W0),
    world_objects(W0, [A, B, C|_]),
    once(world_object(W0, A, LA, _, _)),
    world_store_set_arm(LA, [-90,0,1]), world_set_arm(W0, LA, [-90,0,1], W1),
    world_store_set_held(A), world_set_held(W1, A, W2),
    world_store_set_arm([1.25,-3,7], [-90,0,1]), world_set_arm(W2, [1.25,-3,7], [-90,0,1], W3),
    check_same(W3),
    world_store_max_top(A, T3), world_max_top(W3, A, T3b), assertion(T3 =:= T3b),
    world_store_set_held(nothing), world_set_held(W3, nothing, W4),
    world_store_update(A, set_loc([1.25,-3,0])), world_update_object(W4, A, set_loc([1.25,-3,0]), W5),
    check_same(W5),
    world_store_update(B, renamed_to(bee)), world_update_object(W5, B, renamed_to(bee), W6),
    check_same(W6),
    world_store_remove(C), world_remove_object(W6, C, W7),
    check_same(W7),
    world_store_add(obj(new, [9,9,0], [-90,0,1], [1,1,1], [])),
    world_add_object(W7, obj(new, [9,9,0], [-90,0,1], [1,1,1], []), W8),
    check_same(W8),
    world_objects(W8, Ns),
    forall(member(O, Ns), same_answers(W8, O)).

%   Pragma puts the world back after a rehearsal: the same objects, some
%   moved, one held.  Only what differs is changed, and the cells with it.
test(puts_back_a_world_of_the_same_objects) :-
    forall(between(1, 5, _),
           ( random_cell(40, W), world_store_set(W),
             world_objects(W, [A, B|_]),
             world_store_set_held(A),
             world_store_set_arm([-3,7.5,6], [-90,0,1]),
             world_store_update(B, set_loc([9.75,-9.75,0])),
             world_store_set(W),
             check_same(W),
             world_objects(W, Ns),
             forall(member(O, Ns), same_answers(W, O)) )).

:- end_tests(world_store).

initial :- world_initial(W), world_store_set(W).

set_loc(L, obj(N,_,O,F,A), obj(N,L,O,F,A)).
renamed_to(New, obj(_,L,O,F,A), obj(New,L,O,F,A)).

check_same(W) :- world_store_world(WS), assertion(WS == W).
