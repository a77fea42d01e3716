/*  bench.pl -- `make bench` for the planner: wall time per task on the
    appendix worlds and on a 20-part tower reversal, world files of 1,000
    and 10,000 parts, and MOVES.MIC's cost per line.  Output is silenced
    while timing; each figure is the mean of several runs.  */
:- create_prolog_flag(rvg_embedded, true, []).
:- prolog_load_context(directory, D),
   atom_concat(D, '/../../prolog/planner.pl', P), use_module(P),
   atom_concat(D, '/util.pl', U), use_module(U).
:- use_module('../../prolog/world').
:- use_module('../../prolog/worldfile').
:- use_module('../../prolog/miclog').
:- use_module('../../prolog/motion').
:- use_module('../../prolog/world_store').

time_runs(Label, N, Setup, Goal) :-
    numlist(1, N, Is),
    foldl([_, T0, T]>>( call(Setup),
                        statistics(cputime, C0), get_time(W0),
                        ( with_output_to(string(_), Goal) -> true ; throw(bench_failed(Label)) ),
                        get_time(W1), statistics(cputime, C1),
                        T is T0 + (W1 - W0), ignore(C1 = C0) ),
          Is, 0, Total),
    Mean is Total / N * 1000,
    format("planner ~w: ~3f ms per run (mean of ~d runs)~n", [Label, Mean, N]).

setup_a :- reset_planner.
setup_f :- reset_planner, autoAnswer(yes),
    repo_path('tests/worlds/appendix_f.pl', F), with_output_to(string(_), initialize(F)).

tower_world(W) :-
    numlist(1, 20, Is),
    foldl([I, Os0, Os]>>( atom_concat(t, I, N), Z is (I-1)*0.4,
                          append(Os0, [obj(N, [7,-3,Z], [-90,0,1], [1,1,0.4], [])], Os) ),
          Is, [], Objs),
    W = w(Objs, arm([5,0,5], [-90,0,3]), nothing).

setup_tower :- reset_planner, autoAnswer(yes), tower_world(W), set_world(W).

reverse_tower :-
    fetchFromTo(t20, [7,3,0]),
    forall(between(1, 19, K), ( I is 20 - K, J is I + 1,
                                atom_concat(t, I, A), atom_concat(t, J, B),
                                putOn(A, B) )).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   World files.  worldfile_load/2 checks the cell with a grid
   (boxes_contact_pairs/2).  The reference is the naive pairwise check,
   kept here only: every pair of parts for overlaps, every part against
   every other for a support, on boxes computed once (the code before
   issue 13 also looked each box up per pair: 54 s for 1,000 parts, and
   10,000 did not finish).  Both check the same thing; the ratio is of
   the checks alone, and the load line is the whole of worldfile_load.
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

naive_physics(Objs, NOverlaps, NFloats) :-
    findall(B, ( member(O, Objs), object_box(O, B) ), Bs),
    aggregate_all(count, ( append(_, [A|Rest], Bs), member(B, Rest), boxes_overlap(A, B) ), NOverlaps),
    aggregate_all(count, ( member(T, Bs), T = box(_,_,_,_,Z,_), \+ same_number(Z, 0),
                           \+ ( member(U, Bs), U \== T, naive_rests(T, U) ) ), NFloats).

naive_rests(box(A0,A1,B0,B1,ZT,_), box(D0,D1,E0,E1,_,ZB)) :-
    same_number(ZT, ZB),
    footprints_overlap(box(A0,A1,B0,B1,0,0), box(D0,D1,E0,E1,0,0)).

grid_physics(Objs, NOverlaps, NFloats) :-
    findall(I-B, ( nth1(I, Objs, O), object_box(O, B) ), IBs),
    boxes_contact_pairs(IBs, Pairs),
    length(Objs, N), pairs_values(IBs, Boxes), compound_name_arguments(BT, b, Boxes),
    aggregate_all(count, ( member(I-J, Pairs), arg(I, BT, A), arg(J, BT, B), boxes_overlap(A, B) ), NOverlaps),
    functor(Sup, s, N),
    forall(( member(I-J, Pairs), arg(I, BT, A), arg(J, BT, B),
             ( naive_rests(A, B), T = I ; naive_rests(B, A), T = J ) ),
           nb_setarg(T, Sup, true)),
    aggregate_all(count, ( between(1, N, I), arg(I, BT, box(_,_,_,_,Z,_)), \+ same_number(Z, 0),
                           arg(I, Sup, F), F \== true ), NFloats).

wall(G, T) :- get_time(T0), once(G), get_time(T1), T is (T1 - T0) * 1000.

bench_world(N, Runs, NaiveRuns) :-
    tmp_file(bench_world, F),
    write_grid_world(F, N),
    load_times(Runs, F, 0, Sum),
    Load is Sum / Runs,
    worldfile_load(F, w(Objs, _, _)),
    wall(grid_physics(Objs, GO, GF), TG),
    (   NaiveRuns > 0
    ->  wall(naive_physics(Objs, NO, NF), TN), Est = '',
        assertion(GO-GF == NO-NF)
    ;   Small is 1000, length(Sub, Small), append(Sub, _, Objs),
        wall(naive_physics(Sub, _, _), T1k),
        TN is T1k * (N / Small) ** 2, Est = ' (estimated: (N/1,000)^2 x its 1,000-part time)'
    ),
    Ratio is TN / TG,
    format("planner world load, ~D parts: ~1f ms (worldfile_load, mean of ~d) | checks: grid ~1f ms, pairwise ~1f ms~w | ratio ~2fx~n",
           [N, Load, Runs, TG, TN, Est, Ratio]),
    delete_file(F).

load_times(0, _, S, S) :- !.
load_times(K, F, S0, S) :-
    wall(worldfile_load(F, _), T), S1 is S0 + T, K1 is K - 1,
    load_times(K1, F, S1, S).

%   MOVES.MIC: the mean cost of a line over the first 200 lines and over
%   the 200 after 3,000 (the log used to be rewritten whole per line).
bench_miclog :-
    tmp_file(bench_mic, F),
    P = p(6,0,3,-90,0,0),
    with_output_to(string(_),
        ( miclog_start(F, p(5,0,0,-90,0,0)),
          miclog_listener(task_started(moveArm([6,0,3]))),
          wall(forall(between(1, 200, _), miclog_listener(moved(P, P, nothing))), T1),
          forall(between(1, 2800, _), miclog_listener(moved(P, P, nothing))),
          wall(forall(between(1, 200, _), miclog_listener(moved(P, P, nothing))), T2),
          miclog_reset )),
    A is T1 / 200, B is T2 / 200, R is B / A,
    format("planner MOVES.MIC per line: ~3f ms (lines 1-200) | ~3f ms (lines 3,001-3,200) | ratio ~2fx~n", [A, B, R]),
    delete_file(F).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The planner's cost per motion (issue 11).

   The baseline of a task is a replay of its own motions with no search:
   the same primitives (planner:perform/2, the gripper's bookkeeping), the
   same listeners, from the same world, in a straight line.  The scaling
   bench runs Appendix A's assemble in cells of 5 to 160 parts (the three
   parts, and 0.5 in cubes on a grid away from the task's paths), so the
   task and its 41 motions are the same and only the cell grows.  Each
   figure is the median of several runs, wall time with output silenced;
   the garbage the setup made (a cell of 160 parts is built and stored
   before every run) is collected before the clock starts, so that it is
   not billed to the task's motions.
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

:- dynamic motion_seen/3.

note_motion(E) :-
    (   motion_kind(E, Kind, To)
    ->  planner:held(H), assertz(motion_seen(Kind, To, H))
    ;   true
    ).

motion_kind(moved(_, To, _), move, To).
motion_kind(opened(_, To), open, To).
motion_kind(gripped(_, To, W), grip(W), To).
motion_kind(rotated(D, _, _, To), rotate(D), To).

%   The motions Goal makes from World: Kind, target and what is held after.
recorded_motions(World, Goal, Ms) :-
    retractall(motion_seen(_, _, _)),
    reset_planner, set_world(World),
    motion_add_listener(bench_record, user:note_motion),
    with_output_to(string(_), once(Goal)),
    motion_remove_listener(bench_record),
    findall(m(K, T, H), motion_seen(K, T, H), Ms).

replay(Ms) :- planner:user_task(replay, foldl(replay_motion, Ms, nothing, _)).

replay_motion(m(K, To, H), H0, H) :-
    planner:perform(K, To),
    (   H == H0 -> true
    ;   H == nothing -> planner:release(H0)
    ;   world_store:world_store_set_held(H)
    ).

median_ms(N, Setup, Goal, Ms) :-
    numlist(1, N, Is),
    maplist([_, T]>>run_ms(Setup, Goal, T), Is, Ts),
    median(Ts, Ms).

%   One run of Goal after Setup, in ms of wall time, output silenced.
run_ms(Setup, Goal, T) :-
    call(Setup),
    garbage_collect, garbage_collect_clauses,     % the setup's garbage is not the task's
    get_time(W0),
    ( with_output_to(string(_), Goal) -> true ; throw(bench_failed(Goal)) ),
    get_time(W1), T is (W1 - W0) * 1000.

median(Ts, M) :- msort(Ts, S), length(S, L), K is L // 2, nth0(K, S, M).

assemble_a :- assemble(part1, part2, [8.0,0.0,0.0]).

bench_assemble_replay :-
    world_initial(W),
    recorded_motions(W, assemble_a, Ms), length(Ms, NM),
    median_ms(101, setup_a, assemble_a, TA),
    median_ms(101, setup_a, replay(Ms), TR),
    R is TA / TR, PM is TA / NM * 1000,
    ( TA =< 0.5 -> Met = met ; Met = 'NOT met' ),
    format("planner assemble (Appendix A): ~3f ms median (~1f us a motion) | replay of its ~d motions, no search: ~3f ms | ratio ~2fx | goal <= 0.5 ms: ~w~n",
           [TA, PM, NM, TR, R, Met]),
    format("goal | planner: Appendix A's assemble | ~3f ms | replay of its ~d motions ~3f ms | ~2fx | <= 0.5 ms | ~w~n",
           [TA, NM, TR, R, Met]).

%   Appendix A's cell and N - 3 small cubes on a grid behind the arm.
scale_world(N, w(Os, A, H)) :-
    world_initial(w(Os0, A, H)),
    Extra is N - 3,
    findall(obj(Nm, [X,Y,0], [-90,0,0.5], [0.5,0.5,0.5], [colour-red]),
            ( between(1, Extra, I), atom_concat(cube, I, Nm), J is I - 1,
              X is -4 - 0.6*(J mod 10), Y is -6 + 0.6*(J // 10) ),
            Xs),
    append(Os0, Xs, Os).

%   The cell is built afresh for each run, so the bench holds no world
%   term on the stacks while the task runs (every collection of garbage
%   would mark it, and bill the bench's own data to the task's motions).
scale_setup(N) :- reset_planner, scale_world(N, W), set_world(W).

%   The cell sizes take turns, run after run, so that each is timed in the
%   same state of the process (the event memory fills up to its 50
%   requests over the first runs, and then drops one with each new one).
bench_scaling :-
    Ns = [5, 20, 40, 80, 160],
    maplist([N, N-NM]>>( scale_world(N, W), recorded_motions(W, assemble_a, Ms), length(Ms, NM) ),
            Ns, NMs),
    numlist(1, 31, Runs),
    findall(N-T, ( member(_, Runs), member(N, Ns), run_ms(scale_setup(N), assemble_a, T) ), NTs),
    maplist([N-NM, N-PM]>>( findall(T, member(N-T, NTs), Ts), median(Ts, Med),
                            PM is Med / NM * 1000 ),
            NMs, Ps),
    memberchk(5-P5, Ps), memberchk(160-P160, Ps), R is P160 / P5,
    ( R =< 1.5 -> Met = met ; Met = 'NOT met' ),
    format("planner per motion (Appendix A's assemble, 41 motions) by parts in the cell:"),
    forall(member(N-PM, Ps), format(" ~d: ~1f us", [N, PM])),
    format(" | ratio 160/5 ~2fx | goal <= 1.5x: ~w~n", [R, Met]),
    format("goal | planner: cost a motion, 160 parts | ~1f us | 5 parts ~1f us | ~2fx | <= 1.5x | ~w~n",
           [P160, P5, R, Met]).

main :-
    bench_assemble_replay,
    bench_scaling,
    time_runs('assemble (Appendix A)', 50, setup_a, assemble(part1, part2, [8.0,0.0,0.0])),
    time_runs('stack (Appendix F)', 50, setup_f, stack(part1, part2, part3, [3.0,3.0,0.0])),
    time_runs('20-part tower reversal (20 tasks)', 5, setup_tower, reverse_tower),
    setup_tower, with_output_to(string(_), reverse_tower),
    current_world(W),
    (   forall(between(1, 19, I), ( J is I + 1, atom_concat(t, I, A), atom_concat(t, J, B),
                                    world_rests_on(W, A, B) ))
    ->  format("planner tower reversal check: t1 on t2 on ... on t20 at [7,3,0]: ok~n")
    ;   format("planner tower reversal check: FAILED~n"), halt(1)
    ),
    bench_world(1000, 5, 1),
    bench_world(10000, 3, 0),
    bench_miclog.
