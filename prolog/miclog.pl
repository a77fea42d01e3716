/*  miclog.pl -- the MOVES.MIC log of saveMoves/1: a listener on motion.pl.

    Every motion the planner makes becomes a MIC statement, and the task
    structure becomes MIC comments, in the exact format of Appendix C.

    The file is appended to, a line at a time, as the lines come: each
    write opens the file in append mode with an advisory lock
    (open/4's lock(exclusive), fcntl on POSIX), writes whole lines and
    closes it.  So a line costs the same at the 3,000th command as at the
    first, the file is complete and parseable after every line (a task
    that fails midway, a process that dies), and two planners logging to
    one file both keep their logs: their lines interleave, each line whole.
    No temporary file is made.  The bytes already in the file are never
    rewritten.

    The target must be a regular file, or not exist yet in a directory
    that does: a directory, a device, a FIFO or a socket is refused
    (miclog_problem/2, before logging starts; and before every write, in
    case it changed).  A symlink is written through: the link stays a link.

    Encoding: lines are written in the encoding the file already has.  A
    file that is valid UTF-8 (ASCII included) or empty, or a new file, gets
    UTF-8; a file with a UTF-16 byte-order mark gets UTF-16 of that byte
    order; any other file is taken as ISO Latin-1, one character a byte,
    and a character Latin-1 cannot hold is written as \x<hex>\ (only part
    names in comments can have one).  A file that does not end with a
    newline gets one before the first line written.

    The header.  A file that is new (or empty) when its first line is
    written starts with Appendix C's header, naming the first task logged
    and the date saveMoves(yes) was typed.  The task is only known when it
    starts, so saveMoves on a new file keeps its first lines ("(* File
    Re-Opened For Output *)" and the arm's point) until the first task
    starts, then writes header and lines at once; if logging stops before
    any task (saveMoves(no), halt), the header says so.  A file that
    already has content is appended to without a header.  Each
    saveMoves(yes) writes "(* File Re-Opened For Output *)" and the arm's
    current point, so the program starts where the arm is.

    A write that fails (a full disk, a path that became a directory) is
    reported once, and logging stops.
*/

:- module(miclog,
          [ miclog_start/2,               % +File, +Point
            miclog_problem/2,             % +File, -Why
            miclog_stop/0,
            miclog_reset/0,
            miclog_active/1,              % -File
            miclog_listener/1,            % +Event
            miclog_lines/1                % -Lines (for tests)
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled, for this file (issue 11)
:- use_module(library(apply)).
:- use_module(library(lists)).
:- autoload(library(readutil), [read_file_to_codes/3, read_file_to_string/3]).  % lazy, off the start-up path
:- use_module(render).

:- dynamic
    active/1,          % the name logging was started with (printed)
    target/1,          % its absolute path
    encoding_/1,       % the encoding the lines are written in
    opened/1,          % the date saveMoves was typed, for a header
    task/1,            % the first user task logged, for the header
    pending/1,         % lines kept until the first task (a new file)
    tail/2.            % tail(Size, EndsInNewline) of the file as found

%!  miclog_problem(+File, -Why) is semidet.
%
%   File cannot take a MOVES log, because of Why: it is a directory, a
%   device, FIFO or socket, it cannot be written, or its directory does not
%   exist.
miclog_problem(Name, Why) :-
    absolute_file_name(Name, File),
    target_problem(File, Why).

target_problem(File, Why) :-
    (   exists_directory(File)
    ->  Why = 'it is a directory'
    ;   exists_file(File)
    ->  \+ access_file(File, append), Why = 'permission denied'
    ;   catch(size_file(File, _), _, fail)
    ->  Why = 'it is not a regular file (a device, FIFO or socket)'
    ;   file_directory_name(File, Dir),
        (   \+ exists_directory(Dir)
        ->  format(atom(Why), "there is no directory ~w", [Dir])
        ;   \+ access_file(Dir, write)
        ->  format(atom(Why), "permission denied in ~w", [Dir])
        )
    ).

%!  miclog_start(+File, +Point) is det.
%
%   Begins (or resumes) logging to File at the arm's point p/6.  The
%   caller has checked miclog_problem/2.
miclog_start(Name, Point) :-
    absolute_file_name(Name, File),
    (   target(File), pending(_)
    ->  true                                  % still before the first task
    ;   miclog_stop,
        forget,
        assertz(target(File)),
        file_state(File, Enc, Tail),
        assertz(encoding_(Enc)),
        (   Tail = tail(0, _)
        ->  get_time(Now),
            format_time(atom(Date), '%a %b %e %H:%M:%S %Y', Now),
            assertz(opened(Date)),
            assertz(pending([]))
        ;   Tail = tail(Size, NL), assertz(tail(Size, NL))
        )
    ),
    retractall(active(_)), assertz(active(Name)),
    add_lines(['(* File Re-Opened For Output *)', '']),
    log_point(Point).

%!  miclog_stop is det.  Stops logging; lines kept for a header are written.
miclog_stop :-
    (   pending(_), active(_) -> flush_pending ; true ),
    retractall(active(_)).

%!  miclog_reset is det.  Stops and forgets the file (a new one gets a header).
miclog_reset :-
    miclog_stop,
    forget.

forget :-
    retractall(target(_)), retractall(encoding_(_)), retractall(opened(_)),
    retractall(task(_)), retractall(pending(_)), retractall(tail(_, _)).

miclog_active(File) :-
    active(File).

:- at_halt(miclog_stop).

%!  miclog_listener(+Event) is det.
miclog_listener(Event) :-
    (   active(_) -> event(Event) ; true ).

event(comment(plain, F, As)) :- !,
    comment_text(F, As, T), format(atom(L), "(* ~w *)", [T]), add_lines([L]).
event(comment(correction, F, As)) :- !,
    comment_text(F, As, T), format(atom(L), "(** ~w **)", [T]), add_lines([L]).
event(task_started(Goal)) :- !,
    (   task(_) -> true ; assertz(task(Goal)) ),
    (   pending(_) -> flush_pending ; true ).
event(moved(_, To, _)) :- !,
    log_point(To).
event(rotated(_, _, _, To)) :- !,
    log_point(To).
event(opened(_, _)) :- !,
    add_lines([open]).
event(gripped(_, _, W)) :- !,
    fixed2(W, T), format(atom(L), "grip ( ~w )", [T]), add_lines([L]).
event(_).

%   A comment's text (and the header's task) cannot end the comment
%   early: a part's name with "*)" in it (names may hold any printable
%   character) is written "* )".
%   Nor break the line: names have no control characters (world.pl).
comment_text(F, As, T) :-
    maplist(display_arg, As, Ds),
    format(atom(T0), F, Ds),
    comment_safe(T0, T).

comment_safe(T0, T) :-
    atomic_list_concat(Parts, '*)', T0),
    atomic_list_concat(Parts, '* )', T).

log_point(p(X,Y,Z,P,R,G)) :-
    maplist(fixed2, [X,Y,Z,P,R,G], Ts),
    format(atom(L), "move ( ~w, ~w, ~w, ~w, ~w, ~w )", Ts),
    add_lines([L]),
    (   active(File) -> format("Logging move to ~w~n", [File]) ; true ).

add_lines(Ls) :-
    (   \+ active(_)
    ->  true
    ;   retract(pending(P0))
    ->  append(P0, Ls, P), assertz(pending(P))
    ;   append_lines(Ls)
    ).

header_lines(Lines) :-
    (   task(T) -> goal_header_text(T, TaskText0), comment_safe(TaskText0, TaskText)
    ;   TaskText = '(no task: logging stopped before the first one)'
    ),
    (   opened(Date) -> true ; Date = '' ),
    format(atom(Opened), "File opened on: ~w", [Date]),
    Lines = [ '(*****',
              'The following file was generated by the MIC Planner System',
              'for the task:',
              TaskText,
              '',
              'This code can be compiled into native commands for',
              'the TeachMover instructional robot by Microbot, Inc.',
              'using the MIC Compiler System.',
              '*****)',
              '',
              '(* =START= File generated by MIC Planner:',
              Opened,
              '',
              '*)' ].

%   The kept lines of a new file, with the header if the file is still
%   new (or empty) now: another planner may have created it meanwhile.
flush_pending :-
    retract(pending(Ls)),
    header_lines(Head),
    write_locked(header_if_new(Head, Ls)).

append_lines(Ls) :-
    write_locked(lines(Ls)).

%!  write_locked(+What) is det.
%
%   Appends to the target under an exclusive advisory lock.  Any failure
%   is reported once and stops logging.
write_locked(What) :-
    target(File), encoding_(Enc),
    (   target_problem(File, Why)
    ->  log_failed(File, Why)
    ;   catch(open(File, append, S, [lock(exclusive), encoding(Enc)]), E, true),
        (   nonvar(E)
        ->  log_failed(File, E)
        ;   ( memberchk(Enc, [utf8, unicode_be, unicode_le]) -> true
            ; set_stream(S, representation_errors(prolog)) ),
            catch(write_what(What, File, S), E1, true),
            (   nonvar(E1)
            ->  catch(close(S, [force(true)]), _, true), log_failed(File, E1)
            ;   catch(close(S), E2, true),
                (   nonvar(E2) -> log_failed(File, E2) ; true )
            )
        )
    ).

write_what(header_if_new(Head, Ls), File, S) :-
    (   size_file(File, 0) -> append(Head, Ls, All) ; All = Ls ),
    put_lines(S, File, All).
write_what(lines(Ls), File, S) :-
    put_lines(S, File, Ls).

put_lines(S, File, Ls) :-
    (   retract(tail(Size, NL))
    ->  (   NL == false, size_file(File, Size) -> nl(S) ; true )
    ;   true
    ),
    forall(member(L, Ls), format(S, "~w~n", [L])).

log_failed(File, Why0) :-
    (   atom(Why0) -> Why = Why0
    ;   Why0 = error(Formal, _) -> format(atom(Why), "~q", [Formal])
    ;   format(atom(Why), "~q", [Why0])
    ),
    format("MOVES log: cannot write ~w: ~w; logging stopped.~n", [File, Why]),
    retractall(active(_)), retractall(pending(_)).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The file as found: its encoding and how it ends.
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   file_state(+File, -Encoding, -tail(Size, EndsInNewline)).
file_state(File, Enc, tail(Size, NL)) :-
    (   exists_file(File), size_file(File, Size), Size > 0
    ->  read_file_to_codes(File, Bytes, [encoding(octet)]),
        bytes_encoding(Bytes, Enc),
        last(Bytes, Last),
        (   Enc == unicode_le -> length(Bytes, N), N2 is N - 2, nth0(N2, Bytes, Lo),
            ( Lo =:= 10, Last =:= 0 -> NL = true ; NL = false )
        ;   Enc == unicode_be -> ( Last =:= 10 -> NL = true ; NL = false )
        ;   Last =:= 10 -> NL = true
        ;   NL = false
        )
    ;   Enc = utf8, Size = 0, NL = true
    ).

bytes_encoding([0xFF, 0xFE|_], unicode_le) :- !.
bytes_encoding([0xFE, 0xFF|_], unicode_be) :- !.
bytes_encoding(Bytes, Enc) :-
    (   valid_utf8(Bytes) -> Enc = utf8 ; Enc = iso_latin_1 ).

valid_utf8([]).
valid_utf8([B|Bs]) :-
    (   B < 0x80 -> valid_utf8(Bs)
    ;   B >= 0xC2, B =< 0xDF -> cont(1, Bs, Rest), valid_utf8(Rest)
    ;   B >= 0xE0, B =< 0xEF -> cont(2, Bs, Rest), valid_utf8(Rest)
    ;   B >= 0xF0, B =< 0xF4 -> cont(3, Bs, Rest), valid_utf8(Rest)
    ).

cont(0, Bs, Bs) :- !.
cont(N, [B|Bs], Rest) :-
    B >= 0x80, B =< 0xBF,
    N1 is N - 1,
    cont(N1, Bs, Rest).

%!  miclog_lines(-Lines) is det.  The file as it stands, as lines (UTF-8).
miclog_lines(Lines) :-
    (   target(File), exists_file(File)
    ->  encoding_(Enc),
        read_file_to_string(File, Text, [encoding(Enc)]),
        split_string(Text, "\n", "", L0),
        ( append(L1, [""], L0) -> true ; L1 = L0 ),
        maplist([S, A]>>atom_string(A, S), L1, Lines)
    ;   Lines = []
    ).
