/*  test_worldfile.pl -- world files: good ones load, bad ones are refused
    with file and line, and the current world stays.  */
:- use_module(util).
:- use_module('../../prolog/worldfile').

bad(Name, File) :- atomic_list_concat(['tests/worlds/bad/', Name, '.pl'], Rel), repo_path(Rel, File).

errors_of(Name, Errs) :-
    bad(Name, F), worldfile_read(F, _, Errs0),
    repo_path('', R),
    maplist([E0, E]>>( atom_concat(R, E, E0) -> true ; E = E0 ), Errs0, Errs).

:- begin_tests(worldfile, [setup(reset_planner), cleanup(reset_planner)]).

test(appendix_worlds_load) :-
    forall(member(N, ['appendix_a.pl', 'appendix_f.pl']),
           ( atom_concat('tests/worlds/', N, Rel), repo_path(Rel, F),
             worldfile_read(F, _, Errs), Errs == [] )).
test(appendix_a_file_is_the_built_in_world) :-
    repo_path('tests/worlds/appendix_a.pl', F), worldfile_read(F, W, []),
    world:world_initial(W0), assertion(W == W0).
test(syntax_error_names_line_and_column) :-
    errors_of(syntax, E), assertion(E == ['tests/worlds/bad/syntax.pl:3:20: syntax error: operator_expected']).
test(unknown_fact) :-
    errors_of(unknown, E),
    assertion(E == ['tests/worlds/bad/unknown.pl:3: unknown fact colour(part1,red) (expected loc/3, feat/2, arm/2, holding/1 or attr/3)']).
test(two_parts_in_one_place) :-
    errors_of(overlap, E), assertion(E == ['tests/worlds/bad/overlap.pl:3: part1 and part2 are in one place (their volumes overlap)']).
test(floating_part) :-
    errors_of(floating, E), assertion(E == ['tests/worlds/bad/floating.pl:3: part2 floats in the air at [8,0,2]: nothing is under it']).
test(loc_without_feat) :-
    errors_of(nofeat, E), assertion(E == ['tests/worlds/bad/nofeat.pl:1: part1 has a loc/3 but no feat/2']).
test(missing_file) :-
    worldfile_read('/nonexistent/w.pl', _, E), assertion(E == ['/nonexistent/w.pl:0: no such file']).
test(refused_file_keeps_the_world, [setup(reset_planner)]) :-
    current_world(W0), bad(overlap, F),
    capture(\+ initialize(F), Out),
    current_world(W), assertion(W == W0),
    format(string(Exp), "Task failed: the world file ~w was refused; the world is unchanged.", [F]),
    assertion(Out == [Exp]).

:- end_tests(worldfile).
