/*  test_props.pl -- properties over random task sequences on random small
    worlds, seeded so that every run checks the same cases.  They run with
    safePlacement(yes) and every question answered yes.  After each task,
    whether it succeeded or failed:

      - no two objects share volume;
      - every object not in the gripper rests on the table or on exactly
        one object;
      - the gripper holds at most one object, and that one is at the arm;
      - stack(A,B,C,L) that succeeded left A on B on C, with C at L.
*/
:- use_module(util).
:- use_module(library(random)).
:- use_module(library(time)).
:- use_module('../../prolog/world').

sizes([0.5, 1, 1.5, 2]).
heights([0.5, 1, 1.5]).

%   A random world of 2..5 parts, some stacked, all within reach.
random_world(W) :-
    random_between(2, 5, N),
    numlist(1, N, Is),
    foldl(add_random_part, Is, w([], arm([5,0,5], [-90,0,3]), nothing), W).

add_random_part(I, W0, W) :-
    atom_concat(p, I, Name),
    sizes(Ss), heights(Hs),
    random_member(L, Ss), random_member(Wd, Ss), random_member(H, Hs),
    G is min(Wd, 3),
    (   between(1, 50, _),
        (   random(R), R < 0.35, world_objects(W0, [_|_])
        ->  world_objects(W0, Ns), random_member(Base, Ns),
            world_object(W0, Base, [BX,BY,_], _, _),
            world_object_box(W0, Base, box(_,_,_,_,_,Top)),
            Top < 3,
            X = BX, Y = BY, Z = Top
        ;   random_between(8, 20, XI), random_between(-12, 12, YI),
            X is XI/2, Y is YI/2, Z = 0
        ),
        box_at([L,Wd,H], [-90,0,G], [X,Y,Z], Box),
        world_box_free(W0, Box, Name),
        \+ ( world_object_box(W0, _, B2), Z =:= 0, footprints_overlap(Box, B2) ),
        \+ ( X < 3, abs(Y) > 3 )          % keep the clear/collide stacks free
    ->  world_add_object(W0, obj(Name, [X,Y,Z], [-90,0,G], [L,Wd,H], []), W)
    ;   W = W0
    ).

random_spot([X,Y,0]) :-
    random_between(8, 20, XI), random_between(-12, 12, YI),
    X is XI/2, Y is YI/2.

random_task(W, Task) :-
    world_objects(W, Ns),
    random_between(1, 10, K),
    (   K =< 3, Ns = [_|_]
    ->  random_member(A, Ns), random_spot(L), Task = fetchFromTo(A, L)
    ;   K =< 6, Ns = [_,_|_]
    ->  random_select(A, Ns, R1), random_member(B, R1), Task = putOn(A, B)
    ;   K =< 9, Ns = [_,_,_|_]
    ->  random_select(A, Ns, R1), random_select(B, R1, R2), random_member(C, R2),
        random_spot(L), Task = stack(A, B, C, L)
    ;   Ns = [_,_|_]
    ->  random_select(A, Ns, R1), random_member(B, R1), random_spot(L),
        Task = assemble(A, B, L)
    ;   Task = true
    ).

invariant_problem(W, Why) :-
    world_held(W, H),
    (   world_object_box(W, A, BA), world_object_box(W, B, BB), A @< B,
        boxes_overlap(BA, BB)
    ->  format(atom(Why), "~w and ~w overlap", [A, B])
    ;   world_object(W, O, [_,_,Z], _, _), O \== H,
        Z > 1.0e-6,
        findall(S, world_rests_on(W, O, S), Ss), length(Ss, NS), NS =\= 1
    ->  format(atom(Why), "~w rests on ~w objects", [O, NS])
    ;   H \== nothing, world_object(W, H, L, _, _), world_arm(W, AL, _), \+ same_point(L, AL)
    ->  format(atom(Why), "held ~w is not at the arm", [H])
    ).

stack_problem(stack(A,B,C,[X,Y,Z]), W, Why) :-
    (   \+ world_rests_on(W, A, B) -> Why = 'A not on B'
    ;   \+ world_rests_on(W, B, C) -> Why = 'B not on C'
    ;   world_object(W, C, [CX,CY,CZ], _, _), \+ same_point([CX,CY,CZ], [X,Y,Z]) -> Why = 'C not at L'
    ).

run_sequence(Seed, Problems) :-
    set_random(seed(Seed)),
    random_world(W0), planner:set_world(W0),
    numlist(1, 8, Ks),
    foldl(run_one(Seed), Ks, [], Problems).

run_one(Seed, K, P0, P) :-
    current_world(W), random_task(W, T),
    catch(call_with_time_limit(20, with_output_to(string(_), (call(planner:T) -> Ok = true ; Ok = false))),
          E, ( Ok = error(E) )),
    current_world(W1),
    (   Ok = error(E)
    ->  P = [Seed-K-T-raised(E)|P0]
    ;   invariant_problem(W1, Why)
    ->  P = [Seed-K-T-Why|P0]
    ;   Ok == true, T = stack(_,_,_,_), stack_problem(T, W1, Why)
    ->  P = [Seed-K-T-Why|P0]
    ;   P = P0
    ).

:- begin_tests(properties, [setup(reset_planner), cleanup(reset_planner)]).

test(random_task_sequences_keep_the_world_physical) :-
    reset_planner, autoAnswer(yes), safePlacement(yes),
    numlist(1, 150, Seeds),
    foldl([S, A0, A]>>(run_sequence(S, P), append(A0, P, A)), Seeds, [], Problems),
    assertion(Problems == []).

test(the_generator_makes_varied_worlds) :-
    findall(N, ( between(1, 40, S), set_random(seed(S)), random_world(W), world_objects(W, Ns), length(Ns, N) ), Counts),
    sort(Counts, Distinct), length(Distinct, D),
    assertion(D >= 3).

test(successful_stacks_are_checked) :-
    %   The property above must see stacks succeed, or it checks nothing.
    reset_planner, autoAnswer(yes), safePlacement(yes),
    aggregate_all(count,
                  ( between(1, 40, S), set_random(seed(S)), random_world(W0),
                    planner:set_world(W0), world_objects(W0, [A,B,C|_]),
                    with_output_to(string(_), planner:stack(A, B, C, [7,0,0])) ),
                  N),
    assertion(N >= 5).

:- end_tests(properties).
