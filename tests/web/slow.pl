/*  slow.pl -- the web view in one planner process (no rvg): a client
    that never reads does not slow the planner, and /say in the planner
    toplevel's setting (Prolog goals, no English).

        swipl tests/web/slow.pl

    The server starts with a queue of 8 events per client.  200 arm moves
    (each a motion event of some 40 frames) are timed with no client, then
    beside a websocket client that opened the stream with a small receive
    buffer and reads no more (nonreader.py): the kernel's buffers fill,
    the client's thread blocks on its socket, its queue fills, and the
    planner must not notice.  A send that waited would stall the planner
    until the client reads, which it does only after the run, so the
    second run may take at most five times the first and 5 s (the
    machine may be busy: the writer thread wants a core too); reading
    the stream afterwards finds the {"type":"resync"} that replaced the
    events dropped.  Then POST /say: "?- moveArm([6,0,3])" runs (yes, the
    arm is there), English is refused with its message, and a request
    with a bad body is a 400.  And a client that closes the stream gets
    the server's close frame and is forgotten.
*/

:- create_prolog_flag(rvg_embedded, true, []).
:- prolog_load_context(directory, D),
   atom_concat(D, '/../../prolog/planner', P), use_module(P),
   atom_concat(D, '/../../prolog/web', W), use_module(W).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(http/http_open)).
:- use_module(library(http/http_client)).
:- use_module(library(http/http_json)).
:- use_module(library(lists)).
:- use_module(library(aggregate)).
:- use_module(library(http/websocket)).
:- use_module(library(time)).

:- initialization(main, main).

:- use_module(tally).

main :-
    tally_prefix('slow'),
    web_start([port(0), queue_size(8), quiet(true), token(slowtest0123456789)]),
    web_url(URL),
    sub_atom(URL, B, _, _, '/?token='), !, sub_atom(URL, 0, B, _, Base),
    atom_concat('http://127.0.0.1:', PA, Base), atom_number(PA, Port),
    moves(200, T0),
    non_reader(Port, S),
    moves(200, T1),
    format("slow: 200 moves in ~3f s with no client, ~3f s beside one that never reads~n", [T0, T1]),
    check('a client that never reads does not slow the planner', T1 =< 5*T0 + 5.0),
    check('the client that never read is told to resync', got_resync(S)),
    check('a client that closes is answered and forgotten', closes(Base)),
    say_checks(Base),
    web_stop,
    check('web_stop stops the server', \+ web_url(_)),
    tally_halt.

moves(N, T) :-
    autoAnswer(yes),
    get_time(T0),
    forall(between(1, N, I),
           ( ( I mod 2 =:= 0 -> Y = 7 ; Y = -7 ),
             with_output_to(string(_), moveArm([6, Y, 3])) )),
    get_time(T1),
    T is T1 - T0.

%   A client that opens the stream with a 2 KB receive buffer and then
%   reads nothing (nonreader.py), until told to.
non_reader(Port, client(In, Out, Pid)) :-
    source_file(main, F), file_directory_name(F, D),
    directory_file_path(D, 'nonreader.py', Py),
    process_create(path(python3), [Py, Port, 'slowtest0123456789'],
                   [stdin(pipe(Out)), stdout(pipe(In)), process(Pid)]),
    read_line_to_string(In, L),
    check('the client that will not read is connected', L == "ready").

got_resync(client(In, Out, Pid)) :-
    format(Out, "read~n", []), close(Out),
    read_line_to_string(In, L), close(In),
    process_wait(Pid, _),
    format("slow: the client that did not read got: ~w~n", [L]),
    sub_string(L, 0, _, _, "resync ").

%   The close handshake: ws_close/3 waits for the server's close frame
%   (5 s at most here); then the server holds no queue for it
%   (web:client_/2, the server's table of clients).
closes(Base) :-
    atom_concat('http://', HP, Base), atomic_list_concat(['ws://', HP, '/events'], WU),
    aggregate_all(count, web:client_(_, _), N0),
    http_open_websocket(WU, WS, [request_header('X-RVG-Token'=slowtest0123456789)]),
    ws_receive(WS, Hello, [format(json)]), Hello.data.type == "hello",
    call_with_time_limit(5, ws_close(WS, 1000, "bye")),
    sleep(0.2),
    aggregate_all(count, web:client_(_, _), N),
    N =:= N0.

say_checks(Base) :-
    atom_concat(Base, '/say', Say),
    Opts = [request_header('X-RVG-Token'=slowtest0123456789), json_object(dict), value_string_as(string)],
    http_post(Say, json(_{text: "?- moveArm([6,0,3])"}), R1, Opts),
    check('a "?- Goal" line runs', ( R1.status == "ok", sub_string(R1.answer, _, _, _, "yes") )),
    check('its world comes back', ( A = R1.world.arm.point, A.x =:= 6, A.z =:= 3 )),
    http_post(Say, json(_{text: "put part1 on part3"}), R2, Opts),
    check('English is refused where there is no parser',
          ( R2.status == "failed", sub_string(R2.answer, _, _, _, "English needs the rvg shell") )),
    check('nothing moved', ( loc(part1, L, _), L == [5,5,0] )),
    http_post(Say, json(_{text: "?- halt"}), R3, Opts),
    check('halt is refused', R3.status == "failed"),
    http_post(Say, json(_{words: 1}), R4, [status_code(C4)|Opts]),
    check('a body without "text" is a 400', ( C4 == 400, R4.status == "error" )).
