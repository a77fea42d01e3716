/*  bench.pl -- `make bench` for the planner: wall time per task on the
    appendix worlds and on a 20-part tower reversal.  Output is silenced
    while timing; each figure is the mean of several runs.  */
:- create_prolog_flag(rvg_embedded, true, []).
:- prolog_load_context(directory, D),
   atom_concat(D, '/../../prolog/planner.pl', P), use_module(P),
   atom_concat(D, '/util.pl', U), use_module(U).
:- use_module('../../prolog/world').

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

main :-
    time_runs('assemble (Appendix A)', 50, setup_a, assemble(part1, part2, [8.0,0.0,0.0])),
    time_runs('stack (Appendix F)', 50, setup_f, stack(part1, part2, part3, [3.0,3.0,0.0])),
    time_runs('20-part tower reversal (20 tasks)', 5, setup_tower, reverse_tower),
    setup_tower, with_output_to(string(_), reverse_tower),
    current_world(W),
    (   forall(between(1, 19, I), ( J is I + 1, atom_concat(t, I, A), atom_concat(t, J, B),
                                    world_rests_on(W, A, B) ))
    ->  format("planner tower reversal check: t1 on t2 on ... on t20 at [7,3,0]: ok~n")
    ;   format("planner tower reversal check: FAILED~n"), halt(1)
    ).
