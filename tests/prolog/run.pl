/*  run.pl -- the planner's test driver: loads every suite, runs them all.

    swipl --on-error=status -q -g main -t halt tests/prolog/run.pl [-- SUITE...]

    plunit reports on stderr; this driver adds the closing line CI reads,
    "N passed, N failed", and exits non-zero on any failure, on a load
    error (--on-error=status) or when fewer tests ran than were loaded.
*/
:- use_module(library(plunit)).
:- create_prolog_flag(rvg_embedded, true, []).

:- dynamic summary/2, hook_error/1.
:- multifile user:message_hook/3.
user:message_hook(plunit(S), silent, _) :-
    is_dict(S), get_dict(passed, S, P), get_dict(failed, S, F0),
    get_dict(failed_assertions, S, FA), F is F0 + FA,
    retractall(summary(_, _)), assertz(summary(P, F)),
    fail.

:- prolog_load_context(directory, D),
   atom_concat(D, '/../../prolog/planner.pl', P),
   use_module(P).

%   The suites: all of them, or those named on the command line after `--`
%   (each loads what it uses, so any of them runs alone).
suites([test_render, test_world, test_golden, test_planner, test_worldfile, test_miclog,
        test_boundaries, test_props, test_safety, test_pragma, test_worldfile_mutations,
        test_launcher, test_relations, test_svg, test_memory, test_world_store]).

chosen(Ts) :-
    current_prolog_flag(argv, Argv),
    suites(All),
    (   Argv == []
    ->  Ts = All
    ;   findall(T, ( member(A, Argv), atom_string(T, A) ), Ts),
        forall(member(T, Ts),
               (   memberchk(T, All) -> true
               ;   format(user_error, "run.pl: no suite ~w (the suites: ~w)~n", [T, All]),
                   halt(2)
               ))
    ).

:- prolog_load_context(directory, D),
   chosen(Ts),
   forall(member(T, Ts),
          ( atomic_list_concat([D, '/', T, '.pl'], F), consult(F) )).

%   plunit (9.0) counts neither a failed setup nor a failed cleanup: the
%   error it prints is counted here, so such a test cannot pass silently.
user:message_hook(error(goal_failed(G), _), error, _) :-
    assertz(hook_error(G)), fail.

main :-
    ( run_tests -> Ok = true ; Ok = false ),
    (   summary(P, F0) -> true ; P = 0, F0 = 1 ),
    aggregate_all(count, hook_error(_), NE),
    F is F0 + NE,
    format("~d passed, ~d failed~n", [P, F]),
    (   Ok == true, F =:= 0, P > 0 -> halt(0) ; halt(1) ).
