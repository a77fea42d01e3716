/*  rvg_planner.pl -- rvg-planner: the MIC Planner's toplevel, set up from
    the command line.

        swipl prolog/rvg_planner.pl -- [OPTION]...     (the source tree)
        rvg-planner [OPTION]...                        (installed)

    The options do what a user would otherwise type first at the
    planner's toplevel: initialize(File), speed(N), autoAnswer(M),
    safePlacement(yes), traceMoves(yes), robotPort(P), connected(yes),
    saveMoves(File); --web PORT starts the web view (web.pl's
    web_start/1).  Then the interactive Prolog toplevel starts, with
    the planner's banner and world first, as `swipl prolog/planner.pl`
    gives them.  Standard input that is not a terminal is read as goals.

    The options are declared once, by the hooks argv_options/4 reads
    (opt_type/3, opt_help/2, opt_meta/2); --help is printed from the same
    table, on standard output (library(main) of SWI-Prolog 9.0 prints its
    own on standard error).  An option's value reaches the planner as a
    term of the type its opt_type/3 declares, never as Prolog text.

    Exit status: 0 (--help, --version, or the toplevel left with halt or
    end of input), 1 a start-up task failed (--connect, --save-moves),
    2 bad usage or a world file refused (as rvg --world).

    `swipl` reads -x and --home=DIR wherever they stand on its command
    line, and takes the first "--" after the script as its own: so run it
    as `swipl prolog/rvg_planner.pl -- OPTION...` (the installed
    rvg-planner does).  The release printed by --version is read from
    ../VERSION beside this directory (the installed layout), else from
    VERSION := in ../config.mk (the source tree).
*/

:- module(rvg_planner, []).
:- use_module(library(main), [argv_options/4]).
:- use_module(library(readutil), [read_line_to_string/2]).
:- use_module(library(lists), [list_to_set/2, member/2]).

%   The planner announces itself when loaded, unless it is embedded (as
%   in rvg): here the announcement waits until the options are read, so
%   --help, --version and bad usage print nothing else.
:- create_prolog_flag(rvg_embedded, true, []).
:- use_module(planner).
:- use_module(console, [console_banner/0]).
:- user:use_module(planner).            % the toplevel's predicates

:- dynamic launcher_dir/1.
:- prolog_load_context(directory, D),
   retractall(launcher_dir(_)), assertz(launcher_dir(D)).

:- initialization(main, main).

program('rvg-planner').

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The options: the hooks of argv_options/4, in the order --help lists
   them.
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

opt_type(world,          world,          file).
opt_type(speed,          speed,          between(0, 15)).
opt_type(auto_answer,    auto_answer,    oneof([yes, no, ask])).
opt_type(safe_placement, safe_placement, boolean).
opt_type(trace_moves,    trace_moves,    boolean).
opt_type(port,           port,           atom).
opt_type(connect,        connect,        boolean).
opt_type(save_moves,     save_moves,     file).
opt_type(web,            web,            between(0, 65535)).
opt_type(h,              help,           boolean).
opt_type(help,           help,           boolean).
opt_type('V',            version,        boolean).
opt_type(version,        version,        boolean).

opt_meta(world,       'FILE').
opt_meta(speed,       'N').
opt_meta(auto_answer, 'MODE').
opt_meta(port,        'PORT').
opt_meta(save_moves,  'FILE').
opt_meta(web,         'PORT').

opt_help(world,          "start from the world file FILE (initialize(FILE))").
opt_help(speed,          "arm speed 0..15 (speed(N)); default 10").
opt_help(auto_answer,    "answer the planner's questions: yes, no or ask").
opt_help(safe_placement, "stricter placement (safePlacement(yes))").
opt_help(trace_moves,    "report every arm motion (traceMoves(yes))").
opt_help(port,           "the TeachMover's serial port (robotPort(PORT))").
opt_help(connect,        [ "drive the arm (connected(yes)) on the port of",
                           "--port, else $TEACHMOVER_PORT" ]).
opt_help(save_moves,     [ "log the moves to FILE as MIC (saveMoves(FILE));",
                           "MOVES.MIC is saveMoves(yes)" ]).
opt_help(web,            [ "serve the live web view on PORT (0: a free one);",
                           "prints its URL (docs/web.md)" ]).
opt_help(help,           "show this help").
opt_help(version,        "show the version").

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   main
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

main :-
    current_prolog_flag(argv, Argv),
    parse(Argv, Positional, Opts),
    (   option_set(help, Opts)
    ->  usage
    ;   option_set(version, Opts)
    ->  print_version
    ;   Positional = [A|_]
    ->  usage_error("unexpected argument '~w'", [A])
    ;   start(Opts)
    ).

%!  parse(+Argv, -Positional, -Opts) is det.
%
%   argv_options/4 with errors as terms.  library(main) 9.0 prints its
%   own help on standard error when the argument list is just a help
%   option, so that case is answered here.
parse([A], [], [help(true)]) :-
    help_arg(A), !.
parse(Argv, Positional, Opts) :-
    catch(argv_options(Argv, Positional, Opts, []),
          error(opt_error(E), _),
          option_error(E)).

help_arg(A) :-
    opt_type(O, help, boolean),
    (   atom_length(O, 1) -> atom_concat(-, O, A) ; atom_concat(--, O, A) ).

option_set(Name, Opts) :-
    Opt =.. [Name, V], memberchk(Opt, Opts), V == true.

option_error(unknown_option(_:O)) :- !,
    dashed(O, D),
    usage_error("unknown option '~w'", [D]).
option_error(missing_value(O, _)) :- !,
    dashed(O, D),
    usage_error("option '~w' needs an argument", [D]).
option_error(value_type(O, Type, Found)) :- !,       % O is "speed=20" or speed
    (   sub_atom(O, B, _, _, =) -> sub_atom(O, 0, B, _, O0) ; O0 = O ),
    dashed(O0, D),
    type_text(Type, T),
    usage_error("option '~w' wants ~w, not '~w'", [D, T, Found]).
option_error(E) :-
    phrase(prolog:error_message(opt_error(E)), Lines),
    program(P), format(atom(Prefix), "~w: ", [P]),
    print_message_lines(user_error, Prefix, Lines),
    try_help,
    halt(2).

type_text(between(L, H), T) :- !, format(atom(T), "a whole number ~w..~w", [L, H]).
type_text(oneof(As), T) :- !, atomic_list_concat(As, ', ', T0), atom_concat('one of ', T0, T).
type_text(boolean, 'true or false') :- !.
type_text(Type, T) :- format(atom(T), "a value of type ~q", [Type]).

%   The option as typed: -h, --save-moves (argv_options/4 names it with
%   underscores).
dashed(O, D) :-
    (   atom_length(O, 1)
    ->  atom_concat(-, O, D)
    ;   atomic_list_concat(Parts, '_', O), atomic_list_concat(Parts, -, O1),
        atom_concat(--, O1, D)
    ).

usage_error(Fmt, Args) :-
    program(P),
    format(user_error, "~w: ", [P]), format(user_error, Fmt, Args), nl(user_error),
    try_help,
    halt(2).

try_help :-
    program(P),
    format(user_error, "Try '~w --help' for more information.~n", [P]).

%!  start(+Opts) is det.
%
%   The banner and the world, the settings, the arm, the log; then the
%   toplevel (the goal after main/0: initialization(main, main) would
%   halt).
start(Opts) :-
    console_banner,
    (   memberchk(world(File), Opts)
    ->  (   initialize(File)
        ->  true
        ;   program(P),
            format(user_error, "~w: cannot load the world file ~w~n", [P, File]),
            halt(2)
        )
    ;   world
    ),
    nl,
    forall(member(O, Opts), apply_setting(O)),
    (   option_set(connect, Opts)
    ->  startup_task(connected(yes), "--connect: the arm is not connected")
    ;   true
    ),
    (   memberchk(save_moves(Log), Opts)
    ->  startup_task(saveMoves(Log), "--save-moves: the moves are not logged")
    ;   true
    ),
    (   memberchk(web(Port), Opts)
    ->  start_web(Port)
    ;   true
    ),
    format("Type help. for help.~n"),
    set_prolog_flag(toplevel_goal, prolog).

%   The web view (web.pl), its predicates for the toplevel too; a port
%   in use falls back to a free one.  It cannot start: exit 2.
start_web(Port) :-
    launcher_dir(D),
    directory_file_path(D, 'web.pl', F),
    user:use_module(F),
    web:web_start_text([port(Port), fallback(true)], Why),
    (   Why == ''
    ->  true
    ;   program(P),
        format(user_error, "~w: cannot start the web view: ~w~n", [P, Why]),
        halt(2)
    ).

apply_setting(speed(N))                :- !, speed(N).
apply_setting(auto_answer(M))          :- !, autoAnswer(M).
apply_setting(safe_placement(true))    :- !, safePlacement(yes).
apply_setting(safe_placement(false))   :- !, safePlacement(no).
apply_setting(trace_moves(true))       :- !, traceMoves(yes).
apply_setting(port(P))                 :- !, robotPort(P).
apply_setting(_).

%   A task of the planner's that says why it failed; the launcher stops.
startup_task(Goal, Why) :-
    (   call(Goal)
    ->  true
    ;   program(P),
        format(user_error, "~w: ~s; not starting~n", [P, Why]),
        halt(1)
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   --help and --version
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

usage :-
    program(P),
    format("usage: ~w [OPTION]...~n", [P]),
    format("Start the MIC Planner's Prolog toplevel, set up by the options.~n"),
    format("Options:~n"),
    forall(option_line(Names, Help), print_option(Names, Help)),
    format("Goals are read from standard input when it is not a terminal.~n"),
    format("Exit status: 0 the toplevel was left (halt or end of input), 1 a~n"),
    format("start-up task failed (--connect, --save-moves), 2 bad usage or a~n"),
    format("world file refused.  See ~w(1) and rvg-world(5).~n", [P]).

%!  option_line(-Names, -Help) is nondet.  One line of --help per option
%   name, in the order of opt_type/3: "-h, --help", "--world=FILE".
option_line(Names, Help) :-
    findall(N, opt_type(_, N, _), Ns0), list_to_set(Ns0, Ns),
    member(N, Ns),
    findall(F, ( opt_type(O, N, T), spelled(O, N, T, F) ), Fs),
    atomic_list_concat(Fs, ', ', Names),
    opt_help(N, Help).

spelled(O, N, T, F) :-
    dashed(O, D),
    (   T == boolean -> F = D
    ;   opt_meta(N, M), atom_length(O, 1) -> atomic_list_concat([D, ' ', M], F)
    ;   opt_meta(N, M) -> atomic_list_concat([D, =, M], F)
    ).

%   Help is a string or a list of lines (as library(main) takes it).
print_option(Names, Help) :-
    (   is_list(Help) -> Lines = Help ; Lines = [Help] ),
    atom_length(Names, L),
    (   L =< 22
    ->  Lines = [First|Rest], format("  ~w~t~24|  ~s~n", [Names, First])
    ;   format("  ~w~n", [Names]), Rest = Lines
    ),
    forall(member(R, Rest), format("~t~26|~s~n", [R])).

print_version :-
    program(P),
    (   release(V)
    ->  format("~w (RVG System) ~w~n", [P, V])
    ;   launcher_dir(D),
        format(user_error, "~w: the release is not known: neither ~w/../VERSION nor VERSION := in ~w/../config.mk~n",
               [P, D, D]),
        halt(1)
    ).

%!  release(-Version) is semidet.  ../VERSION (installed), else the
%   VERSION := of config.mk, the build's settings (the source tree).
release(V) :-
    launcher_dir(D),
    (   atom_concat(D, '/../VERSION', F), exists_file(F)
    ->  file_lines(F, [L|_]), split_string(L, "", " \t", [S]), S \== ""
    ;   atom_concat(D, '/../config.mk', F), exists_file(F),
        file_lines(F, Ls),
        member(L, Ls), config_version(L, S)
    ),
    !,
    atom_string(V, S).

%   `VERSION := 1.0.0`, the line of config.mk that holds the release.
config_version(L, V) :-
    string_concat("VERSION", R0, L),
    split_string(R0, "", " ", [R1]),
    string_concat(":=", R2, R1),
    split_string(R2, "", " ", [V]),
    V \== "".

file_lines(F, Ls) :-
    setup_call_cleanup(open(F, read, S), read_lines(S, Ls), close(S)).

read_lines(S, Ls) :-
    read_line_to_string(S, L),
    (   L == end_of_file -> Ls = [] ; Ls = [L|Ls1], read_lines(S, Ls1) ).
