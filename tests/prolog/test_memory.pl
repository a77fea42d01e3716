/*  test_memory.pl -- the event memory (prolog/memory.pl) through its API.

    Planner tasks are run offline on the built-in cell (part1 at [5,5,0],
    part2 at [5,-5,0], part3 at [8,0,0]); the memory hears them through
    the motion interface like any listener.  Checked: the goal tree of a
    stack (its tasks, subtasks and motions, their parents and order in
    time), the clearing subtasks, the worlds before and after a node, the
    parts a node touched, that a rehearsal leaves no trace, that a failed
    task is kept as failed, and that 10,000 requests stay within the
    bound.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- dynamic six_parts_file/1.
:- use_module('../../prolog/planner').
:- use_module('../../prolog/memory').
:- use_module('../../prolog/motion').
:- use_module('../../prolog/world').

fresh :-
    world_initial(W), set_world(W), retractall(planner:motionCommand(_,_,_)),
    memory_reset, memory_set_limit(50).

with_yes(G) :-
    setup_call_cleanup(autoAnswer(yes), G, retractall(planner:setting(auto_answer, _))).

quiet(G) :- with_output_to(string(_), G).

:- prolog_load_context(directory, D),
   atom_concat(D, '/../worlds/six_parts.pl', F),
   assertz(six_parts_file(F)).
six_parts(F) :- six_parts_file(F).

kind_node(K, N) :- memory_nodes(Ns), member(N, Ns), memory_node(N, K), !.

kinds(Ns, Ks) :- maplist([N, K]>>memory_node(N, K), Ns, Ks).

:- begin_tests(memory, [setup(fresh), cleanup(fresh)]).

test(stack_tree) :-
    fresh,
    quiet(stack(part1, part2, part3, [8,0,0])),
    memory_requests([R]),
    memory_node(R, request(none, none, [stack(part1,part2,part3,[8,0,0])])),
    memory_children(R, [T]),
    memory_node(T, task(stack(part1,part2,part3,[8,0,0]))),
    memory_parent(T, R),
    memory_children(T, Steps), kinds(Steps, Ks),
    Ks == [fetchFromTo(part3, dest([8,0,0])), putOn(part2, part3), putOn(part1, part2)],
    Steps = [S1, S2, S3],
    memory_span(S1, A1, B1), memory_span(S2, A2, B2), memory_span(S3, A3, _),
    memory_span(T, AT, BT),
    assertion((AT < A1, B1 < A2, B2 < A3, A3 < BT)),
    memory_children(S2, [F2]), memory_node(F2, fetchFromTo(part2, on(part3))),
    memory_children(F2, FC), kinds(FC, [fetch(part2), placeAt([8,0,0])]).

test(motions_are_leaves_in_order, [nondet]) :-
    fresh,
    quiet(stack(part1, part2, part3, [8,0,0])),
    memory_nodes(Ns),
    include([N]>>memory_node(N, motion(_)), Ns, Ms),
    length(Ms, NM), assertion(NM > 10),
    forall(member(M, Ms), memory_children(M, [])),
    maplist([M, S]>>memory_span(M, S, S), Ms, Ss),
    msort(Ss, Ss),                        % in time order
    kind_node(fetch(part2), F), memory_descendant(F, G),
    memory_node(G, motion(gripped(_, _, 1.5))).

test(worlds_before_and_after, [nondet]) :-
    fresh,
    quiet(stack(part1, part2, part3, [8,0,0])),
    memory_requests([R]),
    memory_world_before(R, W0), world_initial(W0),
    memory_world_after(R, W1), current_world(W1),
    kind_node(putOn(part1, part2), P),
    memory_world_before(P, WB), world_object(WB, part1, [5,5,0], _, _),
    world_rests_on(WB, part2, part3),
    memory_world_after(P, WA), world_rests_on(WA, part1, part2),
    kind_node(motion(opened(_, _)), O), memory_world_after(O, WO),
    world_held(WO, nothing).

test(touched) :-
    fresh,
    quiet(stack(part1, part2, part3, [8,0,0])),
    memory_requests([R]),
    memory_touched(R, [part3, part2, part1]),
    kind_node(putOn(part2, part3), P),
    memory_touched(P, [part2]).

test(clear_top_and_store, [nondet]) :-
    fresh,
    quiet(putOn(part2, part1)),
    quiet(fetch(part3)),
    with_yes(quiet(putOn(part1, part3))), % part2 is on part1; part3 is held
    memory_requests([_, _, R]),
    memory_children(R, [T]),
    memory_descendant(T, C), memory_node(C, clear_top(part1)),
    memory_children(C, [M]), memory_node(M, fetchFromTo(part2, top_spot(part1, part2))),
    memory_descendant(T, S), memory_node(S, store(part3, _)),
    memory_ancestor(M, T).

test(empty_subtasks_are_not_kept) :-
    fresh,
    quiet(fetch(part1)),
    \+ kind_node(clear_top(_), _),         % nothing was on part1
    \+ kind_node(store(_, _), _).

test(rehearsal_leaves_no_trace) :-
    fresh,
    motion_rehearse(quiet(stack(part1, part2, part3, [8,0,0]))),
    memory_requests([]),
    memory_stats(S), memberchk(nodes(0), S).

test(failed_task_kept) :-
    fresh,
    \+ quiet(moveArm([30,0,0])),
    memory_requests([R]),
    memory_children(R, [T]),
    memory_node(T, task(moveArm([30,0,0]))),
    memory_status(T, failed).

test(pragma_request_events) :-
    fresh,
    motion_notify(request_started("put part1 on part2", 'put part1 on part2', [putOn(part1, part2)])),
    quiet(putOn(part1, part2)),
    motion_notify(request_ended(ok)),
    memory_requests([R]),
    memory_node(R, request("put part1 on part2", 'put part1 on part2', [putOn(part1, part2)])),
    memory_children(R, [T]), memory_node(T, task(putOn(part1, part2))).

test(loading_a_world_is_not_a_request) :-
    fresh,
    six_parts(F), quiet(initialize(F)),
    memory_requests([]),
    quiet(fetch(part4)),
    memory_requests([R]), memory_children(R, [T]), memory_node(T, task(fetch(part4))).

test(bad_arguments, [error(type_error(integer, x))]) :-
    memory_parent(x, _).

test(limit_must_be_positive, [error(type_error(positive_integer, 0))]) :-
    memory_set_limit(0).

%   A run of 10,000 cheap requests keeps the last 50 and no more.
test(ten_thousand_requests_bounded) :-
    fresh,
    forall(between(1, 10000, I),
           ( X is 5 + (I mod 2), quiet(moveArm([X,0,3])) )),
    memory_stats(S),
    memberchk(requests(50), S), memberchk(nodes(N), S), memberchk(deltas(D), S),
    assertion(N =< 50*3), assertion(D =< 50*2),
    memory_requests(Rs), length(Rs, 50),
    last(Rs, R), memory_children(R, [T]), memory_node(T, task(moveArm([5,0,3]))).

%   Whole worlds are kept only now and then (every 16 requests) and the
%   changes between: across those epochs, and after the oldest requests
%   and their epochs are dropped, each request's worlds before and after
%   are still exactly where the arm was then.
test(worlds_across_epochs_and_drops) :-
    fresh,
    numlist(1, 70, Is),
    forall(member(I, Is), ( X is 4 + (I mod 7), quiet(moveArm([X,0,3])) )),
    memory_requests(Rs), length(Rs, 50),
    forall(nth1(J, Rs, R),
           ( I is J + 20, X0 is 4 + ((I - 1) mod 7), X1 is 4 + (I mod 7),
             memory_world_before(R, WB), world_arm(WB, LB, _),
             memory_world_after(R, WA), world_arm(WA, LA, _),
             assertion(LB-LA == [X0,0,3]-[X1,0,3]) )),
    memory_stats(S), memberchk(deltas(D), S), assertion(D =< (50 + 16) * 2).

test(limit_drops_oldest) :-
    fresh,
    memory_set_limit(2),
    quiet(moveArm([6,0,3])), quiet(moveArm([7,0,3])), quiet(moveArm([6,1,3])),
    memory_requests([R1, R2]),
    memory_children(R1, [T1]), memory_node(T1, task(moveArm([7,0,3]))),
    memory_children(R2, [T2]), memory_node(T2, task(moveArm([6,1,3]))).

:- end_tests(memory).
