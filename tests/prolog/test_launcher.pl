/*  test_launcher.pl -- rvg-planner (prolog/rvg_planner.pl) as a user runs
    it: `swipl prolog/rvg_planner.pl -- OPTION...` in a process of its own,
    goals on standard input.  --help and --version on standard output,
    bad usage named on standard error with exit 2, each option doing what
    the goal it stands for does, the toplevel with the planner's banner,
    and option values taken as values, never as Prolog text.  */
:- use_module(util).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(strings)).
:- use_module(library(lists)).

%!  launch(+Args, +Stdin, -Status, -Out, -Err) is det.
%!  launch_in(+Dir, +Args, +Stdin, -Status, -Out, -Err) is det.
%
%   Runs the launcher in Dir (a new temporary directory for launch/5)
%   without TEACHMOVER_PORT in its environment; Status is exit(N).
launch(Args, Stdin, Status, Out, Err) :-
    temp_dir(D),
    launch_in(D, Args, Stdin, Status, Out, Err).

launch_in(Dir, Args, Stdin, Status, Out, Err) :-
    current_prolog_flag(executable, Swipl),
    repo_path('prolog/rvg_planner.pl', L),
    append([ '-u', 'TEACHMOVER_PORT', Swipl, L, '--' ], Args, Argv),
    process_create(path(env), Argv,
                   [ cwd(Dir), stdin(pipe(In)), stdout(pipe(O)), stderr(pipe(E)),
                     process(Pid) ]),
    format(In, "~w", [Stdin]), close(In),
    read_string(O, _, Out), close(O),
    read_string(E, _, Err), close(E),
    process_wait(Pid, Status).

lines(S, Ls) :- split_string(S, "\n", "", Ls0), exclude(==(""), Ls0, Ls).

first_line(S, L) :- lines(S, [L|_]).

release(V) :-
    repo_path('config.mk', F),
    read_file_to_string(F, S, []),
    split_string(S, "\n", "", Ls),
    member(L, Ls), string_concat("VERSION", R0, L),
    split_string(R0, "", " ", [R1]), string_concat(":=", R2, R1),
    split_string(R2, "", " ", [V]), V \== "", !.

%   Every long option a --help text names.
long_options(Help, Os) :-
    findall(O, ( sub_string(Help, B, _, _, "--"),
                 B2 is B + 2, sub_string(Help, B2, 1, _, C), char_type(C, lower),
                 option_at(Help, B, O) ), Os0),
    sort(Os0, Os).

option_at(S, B, O) :-
    string_length(S, N),
    B2 is B + 2,
    option_end(S, B2, N, E),
    Len is E - B, sub_string(S, B, Len, _, O).

option_end(S, I, N, E) :-
    (   I < N, sub_string(S, I, 1, _, C), ( char_type(C, lower) ; C == "-" )
    ->  I1 is I + 1, option_end(S, I1, N, E)
    ;   E = I
    ).

%   Bad usage: exit 2, Message as the first line of standard error, the
%   pointer to --help, nothing on standard output (nothing started).
usage_error(Args, Message) :-
    launch(Args, "", St, Out, Err),
    assertion(St == exit(2)),
    assertion(first_line(Err, Message)),
    assertion(sub_string(Err, _, _, _, "Try 'rvg-planner --help' for more information.")),
    assertion(Out == "").

:- begin_tests(launcher).

test(help_on_stdout_exit_0) :-
    forall(member(H, ['--help', '-h']),
           ( launch([H], "", St, Out, Err),
             assertion(St == exit(0)),
             assertion(first_line(Out, "usage: rvg-planner [OPTION]...")),
             assertion(Err == "") )).

test(help_lists_every_option) :-
    launch(['--help'], "", _, Out, _),
    long_options(Out, Os),
    assertion(Os == ["--auto-answer", "--connect", "--help", "--port", "--safe-placement",
                     "--save-moves", "--speed", "--trace-moves", "--version", "--web", "--world"]),
    assertion(sub_string(Out, _, _, _, "  -V, --version ")),
    assertion(sub_string(Out, _, _, _, "  --world=FILE ")).

test(help_after_other_options) :-
    launch(['--speed', '3', '--help'], "", St, Out, _),
    assertion(St == exit(0)),
    assertion(first_line(Out, "usage: rvg-planner [OPTION]...")).

test(version) :-
    release(V),
    format(string(Want), "rvg-planner (RVG System) ~w", [V]),
    forall(member(A, ['--version', '-V']),
           ( launch([A], "", St, Out, Err),
             assertion(St == exit(0)),
             assertion(lines(Out, [Want])),
             assertion(Err == "") )).

test(bad_usage) :-
    usage_error(['--bogus'], "rvg-planner: unknown option '--bogus'"),
    usage_error(['--bogus=1'], "rvg-planner: unknown option '--bogus'"),
    usage_error(['-x'], "rvg-planner: unknown option '-x'"),
    usage_error(['--world'], "rvg-planner: option '--world' needs an argument"),
    usage_error(['--speed=3', '--save-moves'], "rvg-planner: option '--save-moves' needs an argument"),
    usage_error(['--speed', '16'], "rvg-planner: option '--speed' wants a whole number 0..15, not '16'"),
    usage_error(['--speed=fast'], "rvg-planner: option '--speed' wants a whole number 0..15, not 'fast'"),
    usage_error(['--auto-answer', 'maybe'], "rvg-planner: option '--auto-answer' wants one of yes, no, ask, not 'maybe'"),
    usage_error(['--connect=perhaps'], "rvg-planner: option '--connect' wants true or false, not 'perhaps'"),
    usage_error(['world.pl'], "rvg-planner: unexpected argument 'world.pl'"),
    usage_error(['--', '--help'], "rvg-planner: unexpected argument '--help'").

test(starts_the_toplevel_with_the_banner_and_world) :-
    launch([], "loc(part3, L, _), print(L), nl.\n", St, Out, _),
    assertion(St == exit(0)),
    lines(Out, Ls),
    assertion(Ls = ["Planner by Keith Werkman. Version 1.2, 12/11/85",
                    "part1 is located at: [5,5,0], oriented: [-90,0,1],"|_]),
    assertion(memberchk("Type help. for help.", Ls)),
    assertion(memberchk("[8,0,0]", Ls)).

test(halt_status_is_the_exit_status) :-
    launch([], "halt(3).\n", St, _, _),
    assertion(St == exit(3)),
    launch([], "exitsys.\n", St2, Out, _),
    assertion(St2 == exit(0)),
    assertion(sub_string(Out, _, _, _, "Exiting to the operating system.")).

test(world_file) :-
    repo_path('tests/worlds/appendix_f.pl', F),
    launch(['--world', F], "loc(part2, L, _), print(L), nl.\n", St, Out, _),
    assertion(St == exit(0)),
    lines(Out, Ls),
    format(string(Loaded), "World loaded from ~w.", [F]),
    assertion(Ls = ["Planner by Keith Werkman. Version 1.2, 12/11/85", Loaded|_]),
    assertion(memberchk("part2 is located at: [3,3,2], oriented: [-90,0,1.5],", Ls)),
    assertion(memberchk("[3,3,2]", Ls)),
    % --world=FILE is the same
    atom_concat('--world=', F, A),
    launch([A], "", St2, Out2, _),
    assertion(St2 == exit(0)),
    assertion(sub_string(Out2, _, _, _, Loaded)).

test(world_file_refused_exit_2) :-
    repo_path('tests/worlds/bad/overlap.pl', F),
    launch(['--world', F], "", St, Out, Err),
    assertion(St == exit(2)),
    format(string(Line), "~w:", [F]),
    assertion(sub_string(Err, 0, _, _, Line)),
    format(string(Why), "rvg-planner: cannot load the world file ~w", [F]),
    assertion(sub_string(Err, _, _, _, Why)),
    assertion(sub_string(Out, _, _, _, "Task failed: the world file")),
    assertion(\+ sub_string(Out, _, _, _, "Type help.")).

%   What each setting option sets, as the planner reports it.
test(settings) :-
    launch(['--speed', '3', '--auto-answer=no', '--safe-placement', '--trace-moves'],
           "planner:setting_value(speed, S), planner:setting_value(auto_answer, A), planner:setting_value(safe_placement, P), console:console_trace(T), print(S/A/P/T), nl.\n",
           St, Out, _),
    assertion(St == exit(0)),
    lines(Out, Ls),
    assertion(memberchk("Move trace *ENABLED*.", Ls)),
    assertion(memberchk("3/no/yes/true", Ls)),
    launch([], "planner:setting_value(speed, S), planner:setting_value(auto_answer, A), planner:setting_value(safe_placement, P), console:console_trace(T), print(S/A/P/T), nl.\n",
           _, Out0, _),
    assertion(sub_string(Out0, _, _, _, "10/ask/no/false")),
    launch(['--safe-placement=false', '--no-trace-moves'],
           "planner:setting_value(safe_placement, P), console:console_trace(T), print(P/T), nl.\n", _, Out1, _),
    assertion(sub_string(Out1, _, _, _, "no/false")).

test(save_moves) :-
    temp_dir(D),
    launch_in(D, ['--save-moves', 'log.mic'], "moveArm([5,5,5]).\n", St, Out, _),
    assertion(St == exit(0)),
    assertion(sub_string(Out, _, _, _, "Command output *ENABLED*.")),
    directory_file_path(D, 'log.mic', F),
    read_file_to_string(F, S, []),
    assertion(sub_string(S, _, _, _, "move ( 5.00, 0.00, 0.00, -90.00, 0.00, 0.00 )\nmove ( 5.00, 5.00, 5.00, -90.00, 0.00, 0.00 )")).

test(save_moves_refused_exit_1) :-
    temp_dir(D),
    directory_file_path(D, 'no/such/dir.mic', F),
    launch_in(D, ['--save-moves', F], "", St, Out, Err),
    assertion(St == exit(1)),
    assertion(sub_string(Out, _, _, _, "Task failed: cannot save moves to")),
    assertion(sub_string(Err, _, _, _, "rvg-planner: --save-moves: the moves are not logged; not starting")).

test(connect_without_a_port_exit_1) :-
    launch(['--connect'], "", St, Out, Err),
    assertion(St == exit(1)),
    assertion(( sub_string(Out, _, _, _, "no robot port")
              ; sub_string(Out, _, _, _, "CALC is not available") )),
    assertion(sub_string(Err, _, _, _, "rvg-planner: --connect: the arm is not connected; not starting")).

%   Values cross as atoms: a port or a world file name that looks like
%   Prolog is only a name.
%   --web: the server starts before the toplevel, its URL printed; the
%   toplevel's queries run (with the request lock) and end of input ends
%   it all with status 0.
test(web) :-
    launch(['--web', '0'], "web_url(U), atom(U), write(url_ok), nl.\n", St, Out, _),
    assertion(St == exit(0)),
    assertion(sub_string(Out, _, _, _, "Web view: http://127.0.0.1:")),
    assertion(sub_string(Out, _, _, _, "url_ok")).

test(values_are_not_code) :-
    temp_dir(D),
    launch_in(D, ['--port', 'x\'), open(pwned, write, S), close(S), (\'', '--connect'], "", St, Out, _),
    assertion(St == exit(1)),
    assertion(( sub_string(Out, _, _, _, "cannot connect to x'), open(pwned")
              ; sub_string(Out, _, _, _, "CALC is not available") )),
    launch_in(D, ['--world', 'w), open(pwned2, write, S), close(S'], "", St2, _, Err2),
    assertion(St2 == exit(2)),
    assertion(sub_string(Err2, _, _, _, "w), open(pwned2, write, S), close(S:0: no such file")),
    directory_files(D, Fs),
    assertion(\+ memberchk(pwned, Fs)),
    assertion(\+ memberchk(pwned2, Fs)).

%   The arm on tmsim, CALC's simulator, when both are built.
test(connect_on_tmsim, [condition(tmsim_built(_))]) :-
    tmsim_built(Tmsim),
    temp_dir(D),
    directory_file_path(D, tty, Tty), directory_file_path(D, 'tmsim.log', Log),
    process_create(Tmsim, ['--link', Tty, '--log', Log, '--instant', '--quiet'],
                   [stdout(null), stderr(null), process(Sim)]),
    call_cleanup(( wait_for(Tty, 100),
                   launch_in(D, ['--port', Tty, '--connect'], "moveArm([5,5,5]).\narm(L, _), print(L), nl.\n",
                             St, Out, _) ),
                 ( process_kill(Sim), process_wait(Sim, _) )),
    assertion(St == exit(0)),
    format(string(C), "Connected to the TeachMover on ~w; the arm is at [5,0,0].", [Tty]),
    assertion(sub_string(Out, _, _, _, C)),
    assertion(sub_string(Out, _, _, _, "[5,5,5]")),
    read_file_to_string(Log, S, []),
    assertion(sub_string(S, _, _, _, "@STEP")).

:- end_tests(launcher).

tmsim_built(T) :-
    repo_path('calc/tmsim', T), exists_file(T),
    repo_path('calc/calc.so', So), exists_file(So).

wait_for(F, N) :-
    (   access_file(F, exist) -> true
    ;   N > 0 -> sleep(0.05), N1 is N - 1, wait_for(F, N1)
    ;   fail
    ).
