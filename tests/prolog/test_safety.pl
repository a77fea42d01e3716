/*  test_safety.pl -- the planner never makes an unsafe world (issue 8,
    item 4), with safePlacement(no) as well as yes.

    A world is safe when world_problem/2 finds nothing: no two parts share
    volume (the held one included), every part not in the gripper rests on
    the table or on a part under it, and the held part is at the gripper --
    the rules world files are checked against.  The property test runs
    seeded random worlds (2..6 parts of random sizes and rolls, some
    stacked, some crowding the clear and collide stacks, sometimes one in
    the gripper) through random sequences of planner tasks, every question
    answered yes, and checks the world after every motion and after every
    task, whether the task succeeded or failed.  The unit tests pin the
    cases that broke it: storing the gripper's part on the part about to be
    fetched, a large part stored into a neighbour, Appendix F's NearBy.
*/
:- module(test_safety, []).
:- use_module(library(plunit)).
:- use_module(library(random)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(time)).
:- use_module(util).
:- use_module('../../prolog/planner').
:- use_module('../../prolog/world').
:- use_module('../../prolog/motion').

:- dynamic seen_problem/2.

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Watching every motion
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   The listener: after every event the world must be safe.  The world is
%   replaced after each motion, before the listeners hear of it.
watch(Event) :-
    current_world(W),
    (   world_problem(W, Why)
    ->  assertz(seen_problem(Event, Why))
    ;   true
    ).

%!  watched(:Goal, -Problems, -Lines) is semidet.
%
%   Runs Goal once with the watch on, its output captured as Lines;
%   fails if Goal fails.  Problems are the unsafe states seen after any
%   event, and after Goal.
:- meta_predicate watched(0, -, -).
watched(G, Problems, Out) :-
    retractall(seen_problem(_, _)),
    setup_call_cleanup(
        motion_add_listener(safety, watch),
        capture(( G -> R = true ; R = false ), Out),
        motion_remove_listener(safety)),
    findall(E-Why, retract(seen_problem(E, Why)), P0),
    current_world(W),
    (   world_problem(W, Why) -> append(P0, [end-Why], Problems) ; Problems = P0 ),
    R == true.

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Random worlds
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   Reachable by the simple range check, for the arm's pitch, roll, grip.
in_reach([X,Y,Z]) :-
    \+ planner:simple_problem(p(X,Y,Z,-90,0,3), _),
    S is max(5, Z + 1),
    \+ planner:simple_problem(p(X,Y,S,-90,0,3), _).

table_spot([X,Y,0]) :-
    random_between(5, 20, XI), random_between(-14, 14, YI),
    X is XI/2, Y is YI/2.

%   A random world of 2..6 parts, all in reach, some stacked (centred on
%   the part below or overhanging it), sometimes one more in the gripper.
%   Any world a world file may describe.
random_cell(W) :-
    random_between(2, 6, N),
    numlist(1, N, Is),
    foldl(add_part, Is, w([], arm([5,0,5], [-90,0,3]), nothing), W1),
    (   random(R), R < 0.3,
        random_features(F, Ori),
        W1 = w(Os, A, nothing),
        W2 = w([obj(h, [5,0,5], Ori, F, [])|Os], A, h),
        \+ world_problem(W2, _)
    ->  W = W2
    ;   W = W1
    ).

random_features([L,Wd,H], [-90,Roll,G]) :-
    random_member(L, [0.5, 1, 1.5, 2, 3]),
    random_member(Wd, [0.5, 1, 1.5, 2]),
    random_member(H, [0.5, 1, 1.5]),
    random_member(Roll, [0, 0, 90]),
    G is min(Wd, 3).

add_part(I, W0, W) :-
    atom_concat(p, I, Name),
    random_features(F, Ori),
    (   between(1, 40, _),
        (   random(R), R < 0.35, world_objects(W0, [_|_])
        ->  world_objects(W0, Ns), random_member(Base, Ns),
            world_object(W0, Base, [BX,BY,_], _, _),
            world_object_box(W0, Base, box(_,_,_,_,_,Top)),
            Top < 3,
            random_member(DX, [-1, -0.5, 0, 0, 0.5, 1]), random_member(DY, [-1, -0.5, 0, 0, 0.5, 1]),
            X is BX + DX, Y is BY + DY, Z = Top
        ;   table_spot([X,Y,Z])
        ),
        in_reach([X,Y,Z]),
        world_add_object(W0, obj(Name, [X,Y,Z], Ori, F, []), W1),
        \+ world_problem(W1, _)
    ->  W = W1
    ;   W = W0
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Random tasks
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

random_place([X,Y,Z]) :-
    table_spot([X,Y,_]),
    random_member(Z, [0, 0, 0, 0, 1, 2]).

random_task(W, Task) :-
    world_objects(W, Ns),
    random_between(1, 30, K),
    pick_task(K, Ns, Task).

pick_task(K, [A|As], fetch(O))              :- K =< 4, !, random_member(O, [A|As]).
pick_task(K, [A|As], fetchFromTo(O, L))     :- K =< 8, !, random_member(O, [A|As]), random_place(L).
pick_task(K, Ns, putOn(A, B))               :- K =< 12, Ns = [_,_|_], !,
    random_select(A, Ns, R), random_member(B, R).
pick_task(K, _, placeAt(L))                 :- K =< 14, !, random_place(L).
pick_task(K, Ns, stack(A, B, C, L))         :- K =< 16, Ns = [_,_,_|_], !,
    random_select(A, Ns, R1), random_select(B, R1, R2), random_member(C, R2), table_spot(L).
pick_task(K, Ns, assemble(A, B, L))         :- K =< 18, Ns = [_,_|_], !,
    random_select(A, Ns, R), random_member(B, R), table_spot(L).
pick_task(K, Ns, mate(A, B))                :- K =< 19, Ns = [_,_|_], !,
    random_select(A, Ns, R), random_member(B, R).
pick_task(K, Ns, fasten(A, B))              :- K =< 20, Ns = [_,_|_], !,
    random_select(A, Ns, R), random_member(B, R).
pick_task(K, _, unGrip)                     :- K =< 21, !.
pick_task(K, _, moveArm(L))                 :- K =< 22, !,
    table_spot([X,Y,_]), random_member(Z, [0, 1, 2, 4]), L = [X,Y,Z].
pick_task(K, _, rotateGripper(D))           :- K =< 23, !, random_member(D, [90, -90]).
pick_task(K, [A|As], remove(O))             :- K =< 24, !, random_member(O, [A|As]).
pick_task(K, _, approach(L))                :- K =< 26, !, random_place(L).
pick_task(K, _, grip)                       :- K =< 28, !.
pick_task(K, _, depart)                     :- K =< 29, !.
pick_task(_, _, insert(new, L, F))          :- random_place(L), random_features(F, _).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Sequences
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  run_sequence(+Seed, +Mode, -Problems, -Done) is det.
%
%   The world and the task sequence depend on Seed only, so the two
%   safePlacement modes see the same first world.  Done: the tasks that
%   succeeded.
run_sequence(Seed, Mode, Problems, Done) :-
    reset_planner, autoAnswer(yes), safePlacement(Mode),
    set_random(seed(Seed)),
    random_cell(W0), planner:set_world(W0),
    random_between(10, 20, Steps),
    numlist(1, Steps, Ks),
    foldl(run_step(Seed-Mode), Ks, []-[], Problems0-Done0),
    reverse(Problems0, Problems), reverse(Done0, Done).

run_step(Id, K, P0-D0, P-D) :-
    current_world(W), random_task(W, T),
    catch(call_with_time_limit(20, watched(( planner:T -> Ok = true ; Ok = false ), Ps, Out)),
          E, ( Ok = raised(E), Ps = [], Out = [] )),
    forall(( member(S, Out), sub_string(S, _, _, _, "is not free: storing") ),
           flag(safety_stores_moved, N, N + 1)),
    (   Ok = raised(E) -> P = [Id-K-T-raised(E)|P0]
    ;   Ps = [First|_] -> P = [Id-K-T-First|P0]      % the first unsafe state
    ;   P = P0
    ),
    (   Ok == true -> D = [T|D0] ; D = D0 ).

%   45 seeds, a few seconds; SAFETY_SEEDS=N in the environment for a
%   longer run (3000 seeds pass).
seeds(Seeds) :-
    (   getenv('SAFETY_SEEDS', A), atom_number(A, N) -> true ; N = 45 ),
    numlist(1, N, Seeds).

%   Problems and Done over all seeds; Moved: how many times the store spot
%   was not free and the planner stored elsewhere.
run_all(Mode, Problems, Done, Moved) :-
    flag(safety_stores_moved, _, 0),
    seeds(Seeds),
    foldl([S, P0-D0, P-D]>>( run_sequence(S, Mode, P1, D1),
                             append(P0, P1, P), append(D0, D1, D) ),
          Seeds, []-[], Problems-Done),
    flag(safety_stores_moved, Moved, Moved).

%   The first few problems, for the failure message.
first_problems(Ps, First) :-
    length(Ps, N), M is min(N, 3), length(First, M), append(First, _, Ps).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The tests
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

:- begin_tests(safety, [setup(reset_planner), cleanup(reset_planner)]).

test(random_sequences_never_make_an_unsafe_world_placement_no) :-
    run_all(no, Problems, Done, Moved),
    first_problems(Problems, First),
    assertion(First == []),
    exercised(Done, Moved).

test(random_sequences_never_make_an_unsafe_world_placement_yes) :-
    run_all(yes, Problems, Done, Moved),
    first_problems(Problems, First),
    assertion(First == []),
    exercised(Done, Moved).

%   The property checks something only if tasks of every kind succeed,
%   and the store spot is found taken now and then.
exercised(Done, Moved) :-
    assertion(Moved >= 5),
    length(Done, ND), assertion(ND >= 200),
    forall(member(F, [fetch, fetchFromTo, putOn, placeAt, stack, assemble, unGrip, remove]),
           ( aggregate_all(count, ( member(T, Done), functor(T, F, _) ), N),
             assertion(N >= 2) )).

test(the_generator_makes_varied_and_safe_worlds) :-
    findall(N-Held,
            ( between(1, 45, S), set_random(seed(S)), random_cell(W),
              assertion(\+ world_problem(W, _)),
              world_objects(W, Ns), length(Ns, N), world_held(W, Held) ),
            Cells),
    pairs_keys_values(Cells, Counts, Helds),
    sort(Counts, Distinct), length(Distinct, D), assertion(D >= 4),
    assertion(memberchk(h, Helds)),
    aggregate_all(count, ( between(1, 45, S), set_random(seed(S)), random_cell(W),
                           world_object(W, _, [_,_,Z], _, _), Z > 0 ), Stacked),
    assertion(Stacked >= 5).

%   Issue 8's reproduction: pick up part2, pick up part1, pick up part2.
%   The held part1 used to be stored at [2,-5,0] on part2, which was then
%   pulled out from under it.
test(storing_never_puts_the_part_on_the_part_to_fetch) :-
    forall(member(Mode, [no, yes]),
           ( reset_planner, autoAnswer(yes), safePlacement(Mode),
             watched(( fetch(part2), fetch(part1), fetch(part2) ), Problems, Out),
             assertion(Problems == []),
             assertion(holding(part2)),
             assertion(memberchk("  [2,-5,0] is not free: storing part1 at [2,-3.75,0] instead.", Out)),
             assertion(memberchk("---->Storing object in gripper at [2,-3.75,0]<----", Out)),
             loc(part1, L1, _), assertion(L1 == [2,-3.75,0]),
             current_world(W),
             assertion(\+ world_rests_on(W, part1, _)),
             assertion(\+ world_problem(W, _)) )).

test(a_free_store_spot_is_kept) :-
    reset_planner, autoAnswer(yes),
    watched(( fetch(part1), fetch(part3) ), Problems, Out),
    assertion(Problems == []),
    assertion(memberchk("---->Storing object in gripper at [2,-5,0]<----", Out)),
    assertion(\+ ( member(S, Out), sub_string(S, _, _, _, "is not free") )),
    loc(part1, L, _), assertion(L == [2,-5,0]).

%   A large part held: at [2,-5,0] its box would overlap the neighbour.
test(a_large_part_is_not_stored_into_a_neighbour) :-
    forall(member(Mode, [no, yes]),
           ( reset_planner, autoAnswer(yes), safePlacement(Mode),
             capture(( insert(big, [6,-2.5,0], [3,3,1]),
                       insert(nb, [3.5,-5,0], [1,1,1]) ), _),
             watched(( fetch(big), fetch(part1) ), Problems, Out),
             assertion(Problems == []),
             assertion(holding(part1)),
             loc(big, [X,Y,Z], _),
             assertion(Z =:= 0),
             assertion(\+ [X,Y] == [2,-5]),
             format(string(Line), "  [2,-5,0] is not free: storing big at ~w instead.", [[X,Y,0]]),
             assertion(memberchk(Line, Out)),
             current_world(W), world_object_box(W, big, BB),
             assertion(\+ ( world_object_box(W, O, B), O \== big, footprints_overlap(BB, B) )) )).

%   Appendix F's NearBy spot: the thesis's [3.75,4.25,0] is kept (the
%   golden test), and part1 comes to rest on part3's edge there, lowered
%   from above, instead of sinking 0.25 in into it.
test(appendix_f_nearby_is_kept_and_overlaps_nothing) :-
    reset_planner, autoAnswer(yes),
    repo_path('tests/worlds/appendix_f.pl', F), capture(initialize(F), _),
    retractall(landed(_)),
    setup_call_cleanup(motion_add_listener(landing, note_landing),
                       watched(stack(part1, part2, part3, [3,3,0]), Problems, Out),
                       motion_remove_listener(landing)),
    assertion(Problems == []),
    assertion(memberchk("SUB TASK: FETCH FROM TO. Fetching part1 and placing at [3.75,4.25,0].", Out)),
    assertion(( landed(p(X,Y,Z,_,_,_)), X =:= 3.75, Y =:= 4.25, Z =:= 1 )).

:- dynamic landed/1.
note_landing(opened(_, To)) :- current_world(W), world_held(W, part1), !, assertz(landed(To)).
note_landing(_).

%   Pulling a part out from under another never happens: grip refuses.
test(grip_refuses_a_part_with_something_on_it) :-
    reset_planner,
    capture(( putOn(part1, part2), moveArm([5,-5,0]) ), _),
    watched(\+ grip, Problems, Out),
    assertion(Problems == []),
    assertion(Out == ["Task failed: part2 has part1 on top of it; lifting it would leave part1 in the air."]),
    assertion(holding(nothing)).

test(moveArm_refuses_to_push_the_held_part_into_another) :-
    reset_planner,
    capture(fetch(part1), _),
    current_world(W0),
    watched(\+ moveArm([8,0,0.5]), Problems, Out),
    assertion(Problems == []),
    assertion(Out == ["Task failed: moving part1 to [8,0,0.5] would push it into part3."]),
    current_world(W), assertion(W == W0).

test(turning_a_held_part_into_another_is_refused) :-
    reset_planner, autoAnswer(yes),
    capture(( insert(long, [6,-2,0], [3,1,1]), fetch(long) ), _),
    current_world(W0),
    watched(\+ rotateGripper(90), Problems, Out),
    assertion(Problems == []),
    assertion(Out == ["Task failed: turning long by 90 degrees would push it into part3."]),
    current_world(W), assertion(W == W0).

test(fastening_that_would_overlap_a_neighbour_is_refused) :-
    %   big rests on small, overhanging low; melted, small would grow to
    %   big's 3 x 3 footprint from the table up, into low.
    reset_planner, autoAnswer(yes),
    capture(( insert(low, [2.75,2.5,0], [1,1,0.5]),
              insert(small, [4,2.5,0], [1,1,1]),
              insert(big, [4,2.5,1], [3,3,0.5]) ), _),
    current_world(W0),
    assertion(\+ world_problem(W0, _)),
    watched(\+ fasten(big, small), Problems, Out),
    assertion(Problems == []),
    assertion(Out == ["SUB TASK: FASTEN. Fastening big to small .",
                      "Task failed: fastening big to small would leave low overlapping small."]),
    current_world(W), assertion(W == W0).

:- end_tests(safety).
