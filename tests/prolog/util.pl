/*  util.pl -- helpers shared by the planner's test suites.  */
:- module(test_util,
          [ reset_planner/0,
            capture/2,                    % :Goal, -Lines  (normalised output)
            golden_lines/2,               % +Name, -Lines
            normalise/2,                  % +Text, -Lines
            repo_path/2,                  % +Relative, -Absolute
            run_planner/3,                % +Goals, +Stdin, -Lines
            in_temp_dir/1,                % :Goal
            temp_dir/1,                   % -Dir (new, empty)
            run_planner_in/5,             % +Dir, +Goals, +Stdin, -Out, -Err
            file_bytes/2,                 % +File, -Bytes
            write_grid_world/2            % +File, +N
          ]).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(apply)).
:- use_module(library(strings)).
:- use_module(library(filesex)).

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
    temp_dir(D),
    working_directory(Old, D),
    setup_call_cleanup(true, Goal, working_directory(_, Old)).

%!  temp_dir(-Dir) is det.
%
%   A new empty directory under the temp dir, removed with its contents
%   when the process halts.
temp_dir(D) :-
    tmp_file(rvgtest, D), make_directory(D),
    at_halt(catch(delete_directory_and_contents(D), _, true)).

%!  run_planner_in(+Dir, +Goals, +Stdin, -Out, -Err) is det.
%
%   As run_planner/3, in Dir, with standard output and standard error as
%   strings (not normalised).
run_planner_in(Dir, Goals, Stdin, Out, Err) :-
    current_prolog_flag(executable, Swipl),
    repo_path('prolog/planner.pl', P),
    process_create(Swipl, ['-q', '-g', Goals, '-t', halt, P],
                   [cwd(Dir), stdin(pipe(In)), stdout(pipe(O)), stderr(pipe(E)), process(Pid)]),
    format(In, "~w", [Stdin]), close(In),
    read_string(O, _, Out), close(O),
    read_string(E, _, Err), close(E),
    process_wait(Pid, _).

%!  file_bytes(+File, -Bytes) is det.
file_bytes(F, Bytes) :-
    read_file_to_codes(F, Bytes, [encoding(octet)]).

%!  write_grid_world(+File, +N) is det.
%
%   A world file of N parts (0.5 in cubes, each with a colour): the first
%   half on the table on a grid 0.6 in apart, the rest each on one of
%   them, and the arm at home.  For the scale test and the bench.
write_grid_world(File, N) :-
    Bottom is (N + 1) // 2,
    K is ceiling(sqrt(Bottom)),
    setup_call_cleanup(open(File, write, S),
        ( forall(between(1, N, I),
                 ( J is (I - 1) mod Bottom, Layer is (I - 1) // Bottom,
                   X is -20 + 0.6 * (J mod K), Y is -20 + 0.6 * (J // K), Z is 0.5 * Layer,
                   format(S, "loc(p~d, [~4f,~4f,~1f], [-90,0,0.5]). feat(p~d, [0.5,0.5,0.5]). attr(p~d, colour, red).~n",
                          [I, X, Y, Z, I, I]) )),
          format(S, "arm([5,0,5], [-90,0,3]).~nholding(nothing).~n", []) ),
        close(S)).
