/*  util.pl -- helpers shared by the planner's test suites.  */
:- module(test_util,
          [ reset_planner/0,
            capture/2,                    % :Goal, -Lines  (normalised output)
            golden_lines/2,               % +Name, -Lines
            normalise/2,                  % +Text, -Lines
            repo_path/2,                  % +Relative, -Absolute
            run_planner/3,                % +Goals, +Stdin, -Lines
            in_temp_dir/1                 % :Goal
          ]).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(apply)).
:- use_module(library(strings)).

:- meta_predicate capture(0, -), in_temp_dir(0).

:- prolog_load_context(directory, D),
   atom_concat(D, '/../..', R0), absolute_file_name(R0, R),
   retractall(repo(_)), assertz(repo(R)).
:- dynamic repo/1.

repo_path(Rel, Abs) :- repo(R), atomic_list_concat([R, '/', Rel], Abs).

%!  reset_planner is det.  The built-in world and every option at its default.
reset_planner :-
    world:world_initial(W), planner:set_world(W),
    console:console_set_trace(false),
    miclog:miclog_reset,
    retractall(planner:setting(_, _)),
    retractall(planner:motionCommand(_,_,_)),
    retractall(planner:last_failure_(_)),
    motion:motion_set_actuator(none).

%!  normalise(+Text, -Lines) is det.
%
%   The golden comparison's only normalisations: trailing spaces go,
%   blank lines go.
normalise(Text, Lines) :-
    split_string(Text, "\n", "", Ls0),
    maplist(strip_trailing, Ls0, Ls1),
    exclude(==(""), Ls1, Lines).

strip_trailing(L0, L) :-
    string_codes(L0, Cs0), reverse(Cs0, R0),
    drop_blanks(R0, R), reverse(R, Cs), string_codes(L, Cs).

drop_blanks([C|Cs], R) :- memberchk(C, [0' , 0'\t, 0'\r]), !, drop_blanks(Cs, R).
drop_blanks(R, R).

capture(Goal, Lines) :-
    with_output_to(string(S), (Goal -> true ; true)),
    normalise(S, Lines).

golden_lines(Name, Lines) :-
    atom_concat('tests/golden/', Name, Rel), repo_path(Rel, F),
    read_file_to_string(F, S, []),
    normalise(S, Lines).

%!  run_planner(+Goals, +Stdin, -Lines) is det.
%
%   Runs `swipl -q -g Goals -t halt prolog/planner.pl` as a user would, in
%   the repository, feeding Stdin; Lines is its normalised standard output.
run_planner(Goals, Stdin, Lines) :-
    current_prolog_flag(executable, Swipl),
    repo_path('prolog/planner.pl', P), repo(R),
    process_create(Swipl, ['-q', '-g', Goals, '-t', halt, P],
                   [cwd(R), stdin(pipe(In)), stdout(pipe(Out)), stderr(null), process(Pid)]),
    format(In, "~w", [Stdin]), close(In),
    read_string(Out, _, S), close(Out),
    process_wait(Pid, _),
    normalise(S, Lines).

in_temp_dir(Goal) :-
    tmp_file(rvgtest, D), make_directory(D),
    working_directory(Old, D),
    setup_call_cleanup(true, Goal, working_directory(_, Old)).
