/*  tally.pl -- the web suites' named checks and their closing line.

    check(Name, Goal) runs Goal once, counts it passed, or failed (saying
    so with the suite's prefix); tally_halt/0 prints "PREFIX: N passed,
    N failed" and halts 0 only when nothing failed.  checks.pl and
    slow.pl set their prefix with tally_prefix/1.
*/
:- module(tally, [check/2, tally_prefix/1, tally_halt/0]).
:- use_module(library(aggregate)).

:- dynamic failed/1, passed/0, prefix_/1.

:- meta_predicate check(+, 0).

%!  tally_prefix(+Prefix) is det.
tally_prefix(P) :- retractall(prefix_(_)), assertz(prefix_(P)).

prefix(P) :- ( prefix_(P0) -> P = P0 ; P = web ).

%!  check(+Name, :Goal) is det.
check(Name, Goal) :-
    (   catch(Goal, E, ( print_message(error, E), fail ))
    ->  assertz(passed)
    ;   prefix(P), assertz(failed(Name)), format("~w FAILED: ~w~n", [P, Name])
    ).

%!  tally_halt is det.
tally_halt :-
    aggregate_all(count, passed, NP), aggregate_all(count, failed(_), NF),
    prefix(P), format("~w: ~d passed, ~d failed~n", [P, NP, NF]),
    ( NF =:= 0 -> halt(0) ; halt(1) ).
