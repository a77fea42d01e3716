/*  web.pl -- the live web view of the cell: an HTTP server, its JSON API
    and a websocket of the planner's events (docs/web.md).

    The process that owns the world (rvg, or the planner toplevel) serves
    the page, the world as JSON, POST /say and a websocket of events with
    SWI-Prolog's own HTTP server.  Three things make it safe to leave on:

      - it binds to 127.0.0.1 unless an address is given, and every
        request but the page's static files needs the token made at start
        (printed on the terminal with the URL); a request whose Origin is
        not the server's own is refused, so another page cannot drive the
        arm;
      - a browser never slows the planner: the motion listener hands each
        event, already serialised, to every client's bounded queue with a
        timeout of 0; a client whose queue is full loses its backlog and is
        told to resync; each client's queue is drained by its own thread;
      - a sentence from the web runs through the same path as a typed
        line (in rvg: the C parser, rvg_c:parse_line/2, then
        pragma:pragma_line/2), in a worker thread, under the one mutex
        `rvg_request` every request takes (the shell's too: rvg-c/plan.c),
        so the parser and the world are never used by two at once.

    A question back during a web request (which one? create it?) is sent
    to the page as the reply of that POST /say; the worker then waits, at
    most answer_timeout seconds (default 120), for the next POST /say with
    "answer": true; without one the question has no answer, which Pragma
    takes as a refusal.
*/

:- module(web,
          [ web_start/1,                  % +Options
            web_stop/0,
            web_url/1,                    % -URL
            web_world_json/1,             % -Dict
            web_serialised/1              % :Goal
          ]).
:- use_module(library(http/thread_httpd)).
:- use_module(library(http/http_dispatch)).
:- use_module(library(http/http_json)).
:- use_module(library(http/json)).
:- use_module(library(http/websocket)).
:- use_module(library(http/http_header), []).
:- use_module(library(prolog_stream)).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(readutil)).
:- use_module(world).
:- use_module(render, [display_arg/2, goal_text/2]).
:- use_module(motion).
:- use_module(ask).
:- use_module(planner).
:- use_module(pragma).
:- use_module(svg, [world_cell_svg/2]).

:- meta_predicate web_serialised(0).

:- dynamic
    server_/5,              % server_(Port, Address, Token, URL, Options)
    client_/2,              % client_(Id, Queue): a websocket's outbox
    world_seen_/2,          % world_seen_(Seq, World): the last world sent
    reply_to_/1,            % the queue of the POST /say waiting for the worker
    pending_/1,             % pending_(AnswerQueue): a question waits for an answer
    out_/1,                 % out_(String): a web request's output so far
    prev_reader_/2,         % prev_reader_(Which, Reader): before web_start
    motion_start_/3,        % motion_start_(T0, Frames, EstimateMs)
    ms_per_frame_/1.        % how long the arm took per frame, measured

:- thread_local worker_/0.  % this thread runs a web request

web_dir(D) :-
    source_file(web:web_start(_), F),
    file_directory_name(F, D0),
    directory_file_path(D0, web, D).

three_dir('/usr/share/javascript/three').

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Start and stop
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  web_start(+Options) is det.
%
%   Starts the server.  Options: port(P) (0, the default, takes a free
%   port; fallback(true) takes a free one when P is in use), address(A)
%   (default '127.0.0.1'), token(T) (default: 32 hex digits from
%   /dev/urandom), goal_lines(Bool) ("?- Goal" lines accepted by /say;
%   default true), answer_timeout(Seconds) (default 120), queue_size(N)
%   (events a client may have waiting, default 256), quiet(Bool) (do not
%   print the URL).  Prints "Web view: URL" on user_output.
web_start(Options) :-
    must_be(list, Options),
    (   server_(_, _, _, URL0, _)
    ->  permission_error(start, web_server, URL0)
    ;   true
    ),
    option(port(Port0), Options, 0),
    must_be(between(0, 65535), Port0),
    option(address(Addr), Options, '127.0.0.1'),
    must_be(atom, Addr),
    (   option(token(Tok0), Options)
    ->  must_be(atom, Tok0), atom_length(Tok0, TL),
        ( TL >= 8 -> true ; domain_error(token_of_8_or_more_characters, Tok0) ),
        Tok = Tok0
    ;   random_token(Tok)
    ),
    option(answer_timeout(AT), Options, 120), must_be(positive_integer, AT),
    option(queue_size(QS), Options, 256), must_be(positive_integer, QS),
    option(goal_lines(GL), Options, true), must_be(boolean, GL),
    install_handlers,
    bind(Addr, Port0, Options, Port),
    format(atom(URL), "http://~w:~w/?token=~w", [Addr, Port, Tok]),
    assertz(server_(Port, Addr, Tok, URL,
                    [answer_timeout(AT), queue_size(QS), goal_lines(GL)])),
    install_readers,
    current_world(W), assertz(world_seen_(0, W)),
    motion_add_listener(web, web:web_listener),
    thread_create(watch_world, _, [alias(web_world_watch), detached(true)]),
    (   option(quiet(true), Options)
    ->  true
    ;   format(user_output, "Web view: ~w~n", [URL]), flush_output(user_output)
    ).

%   For rvg (plan.c): web_start/1 with its error as one line of text
%   ('' when it started).
web_start_text(Options, Why) :-
    catch(( web_start(Options), Why = '' ), E, message_to_text(E, Why)).

bind(Addr, Port0, Options, Port) :-
    catch(serve(Addr, Port0, Port), E, true),
    (   var(E)
    ->  true
    ;   Port0 =\= 0, option(fallback(true), Options),
        E = error(socket_error(_, _), _)
    ->  format(user_output, "Web view: port ~w is in use; taking a free one~n", [Port0]),
        serve(Addr, 0, Port)
    ;   throw(E)
    ).

serve(Addr, Port0, Port) :-
    (   Port0 =:= 0 -> true ; P = Port0 ),
    http_server(http_dispatch, [port(Addr:P), workers(4)]),
    Port = P.

%!  web_stop is det.  Stops the server and every client's thread.
web_stop :-
    (   retract(server_(Port, _, _, _, _))
    ->  motion_remove_listener(web),
        catch(http_stop_server(Port, []), _, true),
        forall(client_(_, Q), catch(thread_send_message(Q, stop, [timeout(0)]), _, true)),
        catch(thread_signal(web_world_watch, throw(web_stop)), _, true),
        clients_gone(20),
        retractall(world_seen_(_, _)),
        restore_readers
    ;   true
    ).

%   Each client's thread ends when it reads `stop` (one blocked on a
%   dead socket may not): wait for them, at most Tries/10 s.
clients_gone(Tries) :-
    (   \+ client_(_, _) -> true
    ;   Tries =< 0 -> retractall(client_(_, _))
    ;   sleep(0.1), T1 is Tries - 1, clients_gone(T1)
    ).

%   The planner toplevel's halt stops the server first (its threads would
%   not die); rvg stops it itself before Prolog ends (plan.c), and a
%   "?- halt" from the web (a worker thread) is refused by Pragma.
:- at_halt(( current_predicate(rvg_c:parse_line/2) -> true
           ; thread_self(main) -> web_stop
           ; true )).

%!  web_url(-URL) is semidet.  The page's address with the token.
web_url(URL) :-
    server_(_, _, _, URL, _).

random_token(Tok) :-
    setup_call_cleanup(open('/dev/urandom', read, S, [type(binary)]),
                       ( length(Bs, 16), maplist(get_byte(S), Bs) ),
                       close(S)),
    maplist([B, H]>>format(atom(H), "~|~`0t~16r~2+", [B]), Bs, Hs),
    atomic_list_concat(Hs, Tok).

setting(Key, V) :-
    server_(_, _, _, _, Os), Opt =.. [Key, V], memberchk(Opt, Os).

install_handlers :-
    http_handler(root(.), page, [method(get), id(web_page)]),
    http_handler(root('world.json'), world_handler, [method(get)]),
    http_handler(root('cell.svg'), svg_handler, [method(get)]),
    http_handler(root(say), say_handler, [method(post), spawn([])]),
    http_handler(root(events), events_handler, [method(get), spawn([])]),
    http_handler(root(static), static_handler, [method(get), prefix]).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Safety: token and origin
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   guarded(+Request, :Goal): Goal when the request carries the token and
%   comes from our own origin (or names none); else 403.
:- meta_predicate guarded(+, 0).
guarded(Request, Goal) :-
    (   \+ origin_ok(Request)
    ->  forbidden("requests from another origin are refused")
    ;   \+ token_ok(Request)
    ->  forbidden("the token is missing or wrong: open the URL rvg printed")
    ;   call(Goal)
    ).

forbidden(Why) :-
    format("Status: 403 Forbidden~n"),
    format("Content-type: text/plain; charset=UTF-8~n~n"),
    format("403 Forbidden: ~w~n", [Why]).

token_ok(Request) :-
    server_(_, _, Tok, _, _),
    request_token(Request, T),
    T == Tok, !.

request_token(Request, T) :-
    memberchk(x_rvg_token(T0), Request), atom_string(T, T0).
request_token(Request, T) :-
    memberchk(cookie(Cs), Request), memberchk(rvg_token=T0, Cs), atom_string(T, T0).
request_token(Request, T) :-
    memberchk(search(Qs), Request), memberchk(token=T0, Qs), atom_string(T, T0).

origin_ok(Request) :-
    (   memberchk(origin(O), Request)
    ->  server_(Port, Addr, _, _, _),
        own_host(Addr, H),
        format(atom(O), "http://~w:~w", [H, Port])
    ->  true
    ;   \+ memberchk(origin(_), Request)
    ).

own_host(Addr, Addr).
own_host('127.0.0.1', localhost).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The page and the static files
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

page(Request) :-
    (   origin_ok(Request), token_ok(Request)
    ->  server_(_, _, Tok, _, _),
        web_dir(D), directory_file_path(D, 'index.html', F),
        format(atom(Cookie), "rvg_token=~w; Path=/; SameSite=Strict; HttpOnly", [Tok]),
        http_reply_file(F, [unsafe(true), headers(['Set-Cookie'(Cookie),
                                                   'Cache-Control'('no-store')])], Request)
    ;   forbidden("open the URL with the token that rvg printed on its terminal")
    ).

static_handler(Request) :-
    memberchk(path_info(Path), Request),
    (   atom_concat(/, Name, Path), static_file(Name, File)
    ->  http_reply_file(File, [unsafe(true)], Request)
    ;   http_404([], Request)
    ).

%   Only these names: Debian's three.js, and our own files by their bare
%   name (no "/", no "..").
static_file('three.min.js', F) :- !,
    three_dir(D), directory_file_path(D, 'three.min.js', F), exists_file(F).
static_file('OrbitControls.js', F) :- !,
    three_dir(D), directory_file_path(D, 'examples/js/controls/OrbitControls.js', F), exists_file(F).
static_file(Name, F) :-
    atom(Name), Name \== '', \+ sub_atom(Name, _, _, _, '/'), \+ sub_atom(Name, 0, _, _, '.'),
    file_name_extension(_, Ext, Name), memberchk(Ext, [js, css, html, svg, png]),
    web_dir(D), directory_file_path(D, Name, F), exists_file(F).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   GET /world.json
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

world_handler(Request) :-
    guarded(Request, ( web_world_json(D), reply_json_dict(D, [width(0)]) )).

%   GET /cell.svg: the picture svg.pl draws of the same world (the page's
%   view where the browser has no WebGL).
svg_handler(Request) :-
    guarded(Request, ( real_world(W), world_cell_svg(W, T),
                       format("Content-type: image/svg+xml; charset=UTF-8~n~n"),
                       set_stream(current_output, encoding(utf8)),
                       format("~s", [T]) )).

%!  web_world_json(-Dict) is det.
%
%   The current world as the dict GET /world.json sends (docs/web.md).
web_world_json(D) :-
    real_world(W),
    note_world(W, Seq),
    world_dict(W, Seq, D).

%   The world as it is, not as a rehearsal in progress leaves it: read
%   when no request runs (or by the request's own thread, whose listener
%   events come only from real motions); else the last one noted.
real_world(W) :-
    (   mutex_trylock(rvg_request)
    ->  call_cleanup(current_world(W), mutex_unlock(rvg_request))
    ;   world_seen_(_, W0)
    ->  W = W0
    ;   current_world(W)
    ).

world_dict(W, Seq, _{version: "1.0.0", seq: Seq,
                     units: _{length: "inch", angle: "degree"},
                     arm: Arm, parts: Parts,
                     stacks: _{clear: Clear, collide: Collide}}) :-
    arm_dict(W, Arm),
    world_objects(W, Names),
    maplist(part_dict(W), Names, Parts),
    planner:clear_stack(Clear),               % the planner's constants (§3.2.4)
    planner:collide_stack(Collide).

arm_dict(W, _{known: true, point: PD, links: LD, holding: HD}) :-
    world_arm(W, [X,Y,Z], [P,R,G]), !,
    Pt = p(X,Y,Z,P,R,G),
    point_dict(Pt, PD),
    (   links(Pt, L) -> links_dict(L, LD) ; LD = null ),
    held_json(W, HD).
arm_dict(W, _{known: false, point: null, links: null, holding: HD}) :-
    held_json(W, HD).

held_json(W, H) :-
    world_held(W, H0),
    name_json(H0, H).

name_json(H0, H) :-
    (   H0 == nothing -> H = null ; atom_string(H0, H) ).

point_dict(p(X,Y,Z,P,R,G), _{x:X, y:Y, z:Z, pitch:P, roll:R, grip:G}).

links(Pt, L) :-
    robot_ready,
    catch(robot:robot_links(Pt, L), _, fail),
    L = links(_,_,_,_,_,_,_,_).

robot_ready :-
    source_file(web:web_start(_), F),
    file_directory_name(F, D), directory_file_path(D, 'robot.pl', R),
    catch(( use_module(R), robot:robot_available ), _, fail).

links_dict(links(B, S, E, Wr, T, F1, F2, G),
           _{base: B, shoulder: S, elbow: E, wrist: Wr, tip: T, fingers: [F1, F2], grip: G}).

part_dict(W, N, _{name: NS, location: Loc, orientation: _{pitch: P, roll: R, grip: G},
                  size: Feat, box: [X0,X1,Y0,Y1,Z0,Z1], colour: C,
                  attributes: AD, on: On}) :-
    world_object(W, N, Loc, [P,R,G], Feat), !,
    atom_string(N, NS),
    world_object_box(W, N, box(X0,X1,Y0,Y1,Z0,Z1)),
    world_object_attrs(W, N, Attrs),
    (   memberchk(colour-C0, Attrs) -> json_value(C0, C) ; C = null ),
    attrs_dict(Attrs, AD),
    part_on(W, N, On).

attrs_dict(Attrs, D) :-
    findall(K-V, ( member(K0-V0, Attrs), atom(K0), K = K0, json_value(V0, V) ), Ps),
    dict_pairs(D, _, Ps).

json_value(V, V) :- number(V), !.
json_value(V, S) :- atom(V), !, atom_string(V, S).
json_value(V, S) :- string(V), !, S = V.
json_value(V, S) :- term_string(V, S).

part_on(W, N, "gripper") :- world_held(W, N), !.
part_on(W, N, "table") :- world_object(W, N, [_,_,Z], _, _), same_number(Z, 0), !.
part_on(W, N, S) :- world_rests_on(W, N, B), !, atom_string(B, S).
part_on(_, _, null).

%   Seq counts the changes of the world since the server started.
note_world(W, Seq) :-
    with_mutex(web_seq,
               (   world_seen_(S0, W0)
               ->  (   W0 =@= W -> Seq = S0
                   ;   Seq is S0 + 1, retractall(world_seen_(_, _)), assertz(world_seen_(Seq, W))
                   )
               ;   Seq = 0, assertz(world_seen_(0, W))
               )).

%   After a change the clients hear of it; the watcher catches the
%   changes no event announces (insert, remove, initialize, a toplevel
%   goal).
world_changed :-
    real_world(W),
    with_mutex(web_seq, ( world_seen_(S0, W0) -> true ; S0 = -1, W0 = none )),
    (   W0 =@= W
    ->  true
    ;   web_world_json(D),
        broadcast(_{type: "world", world: D})
    ).

watch_world :-
    catch(watch_loop, _, true).

watch_loop :-
    sleep(0.25),
    (   server_(_, _, _, _, _)
    ->  catch(world_changed, E, print_message(warning, E)),
        watch_loop
    ;   true
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Events
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   The motion listener: planner events become JSON events (docs/web.md).
%   It runs in the planner's thread, so it only formats and queues.
web_listener(E) :-
    (   event_dict(E, D) -> broadcast(D) ; true ),
    (   changes_world(E) -> world_changed ; true ).

changes_world(moved(_, _, _)).
changes_world(opened(_, _)).
changes_world(gripped(_, _, _)).
changes_world(rotated(_, _, _, _)).
changes_world(task_done(_)).
changes_world(task_failed(_, _)).

event_dict(task_started(G), _{type: "task_started", goal: T}) :-
    goal_text(G, T0), atom_string(T0, T).
event_dict(task_done(G), _{type: "task_done", goal: T}) :-
    goal_text(G, T0), atom_string(T0, T).
event_dict(task_failed(R, _), _{type: "task_failed", reason: T}) :-
    format(string(T), "~w", [R]).
event_dict(say(F, As), _{type: "say", text: T}) :-
    say_text(F, As, T).
event_dict(summary(F, As), _{type: "say", text: T}) :-
    say_text(F, As, T).
event_dict(motion_started(From, To, _Speed), D) :-
    motion_dict(From, To, D).
event_dict(moved(_, To, _), _{type: "pose", to: TD}) :-
    point_dict(To, TD), motion_done.
event_dict(opened(_, To), _{type: "pose", to: TD}) :-
    point_dict(To, TD), motion_done.
event_dict(gripped(_, To, _), _{type: "pose", to: TD}) :-
    point_dict(To, TD), motion_done.
event_dict(rotated(_, _, _, To), _{type: "pose", to: TD}) :-
    point_dict(To, TD), motion_done.

say_text(F, As, T) :-
    maplist(display_arg, As, Ds),
    format(string(T), F, Ds).

%   A motion, sent when it starts: the frames the arm goes through (one
%   per 0.25 in that a joint or fingertip travels, 2 to 80), and how long
%   it should take on the page: as long as the arm took per frame on the
%   last motions (measured between the start of a motion and its end),
%   at least 40 ms per frame so that offline planning is visible too.
motion_dict(From, To, _{type: "motion", kind: Kind, from: FD, to: TD, held: HD,
                        frames: Frames, duration_ms: Ms}) :-
    point_dict(From, FD), point_dict(To, TD),
    motion_kind(From, To, Kind),
    holding(H0), name_json(H0, HD),                  % not the whole world per motion
    motion_frames(From, To, Frames),
    length(Frames, NF),
    (   ms_per_frame_(MPF) -> true ; MPF = 40 ),
    Ms is round(max(40, MPF) * max(1, NF - 1)),
    get_time(T0),
    retractall(motion_start_(_, _, _)),
    assertz(motion_start_(T0, NF, Ms)).

motion_done :-
    (   retract(motion_start_(T0, NF, _))
    ->  get_time(T1),
        MPF1 is 1000 * (T1 - T0) / max(1, NF - 1),
        (   retract(ms_per_frame_(MPF0)) -> MPF is (MPF0 + MPF1) / 2 ; MPF = MPF1 ),
        assertz(ms_per_frame_(MPF))
    ;   true
    ).

motion_kind(p(X,Y,Z,_,R0,G0), p(X1,Y1,Z1,_,R1,G1), Kind) :-
    (   same_number(X, X1), same_number(Y, Y1), same_number(Z, Z1)
    ->  (   \+ same_number(G0, G1) -> ( G1 > G0 -> Kind = "open" ; Kind = "grip" )
        ;   \+ same_number(R0, R1) -> Kind = "rotate"
        ;   Kind = "move"
        )
    ;   Kind = "move"
    ).

motion_frames(From, To, Frames) :-
    (   links(From, L0), links(To, L1)
    ->  links_travel(L0, L1, D),
        N is max(1, min(79, ceiling(D / 0.25))),
        (   catch(robot:robot_path(From, To, N, Fs), _, fail), is_list(Fs)
        ->  maplist(links_dict, Fs, Frames)
        ;   maplist(links_dict, [L0, L1], Frames)
        )
    ;   Frames = []
    ).

links_travel(L0, L1, D) :-
    L0 =.. [_|Ps0], L1 =.. [_|Ps1],
    append(Pts0, [G0], Ps0), append(Pts1, [G1], Ps1),
    foldl([A, B, M0, M]>>( dist(A, B, X), M is max(M0, X) ), Pts0, Pts1, 0, D0),
    D is max(D0, abs(G1 - G0)).

dist([X0,Y0,Z0], [X1,Y1,Z1], D) :-
    D is sqrt((X1-X0)**2 + (Y1-Y0)**2 + (Z1-Z0)**2).

%   An event to every client: serialised once, queued without waiting.
%   A full queue loses its backlog (the oldest events) and gets a resync.
broadcast(D) :-
    with_output_to(string(S), json_write_dict(current_output, D, [width(0)])),
    forall(client_(_, Q), enqueue(Q, S)).

enqueue(Q, S) :-
    catch(( thread_send_message(Q, text(S), [timeout(0)])
          -> true
          ;  drain(Q), thread_send_message(Q, resync, [timeout(0)])
          -> true
          ;  true ),
          _, true).

drain(Q) :-
    (   thread_get_message(Q, _, [timeout(0)]) -> drain(Q) ; true ).

events_handler(Request) :-
    guarded(Request,
            http_upgrade_to_websocket(client_loop, [subprotocols([])], Request)).

%   A client: the websocket's own thread reads it (a close, or the end
%   of the connection, ends the client); a writer thread of the client's
%   own drains its queue onto the socket, so only it waits when the
%   browser reads slowly.  `stop` (web_stop/0, or the reader at the end)
%   ends the writer, which says goodbye with a close frame.
client_loop(WS) :-
    (   setting(queue_size, QS) -> true ; QS = 256 ),
    message_queue_create(Q, [max_size(QS)]),
    gensym(client, Id),
    assertz(client_(Id, Q)),
    call_cleanup(( web_world_json(W),
                   send_json(WS, _{type: "hello", world: W}),
                   thread_create(client_writer(WS, Q), Writer, []),
                   client_read(WS),
                   stop_writer(Q),
                   thread_join(Writer, _) ),
                 ( retractall(client_(Id, _)),
                   catch(message_queue_destroy(Q), _, true),
                   catch(close(WS, [force(true)]), _, true) )).

client_read(WS) :-
    catch(ws_receive(WS, M), _, M = closed),
    (   is_dict(M), M.opcode \== close
    ->  client_read(WS)
    ;   true
    ).

stop_writer(Q) :-
    (   catch(thread_send_message(Q, stop, [timeout(0)]), _, fail)
    ->  true
    ;   drain(Q), catch(thread_send_message(Q, stop, [timeout(0)]), _, true)
    ).

client_writer(WS, Q) :-
    catch(client_send(WS, Q), _, true).

client_send(WS, Q) :-
    thread_get_message(Q, M),
    (   M == stop
    ->  catch(ws_send(WS, close(1000, "")), _, true)
    ;   M == resync
    ->  send_json(WS, _{type: "resync"}), client_send(WS, Q)
    ;   M = text(S)
    ->  ws_send(WS, text(S)), client_send(WS, Q)
    ;   client_send(WS, Q)
    ).

send_json(WS, D) :-
    with_output_to(string(S), json_write_dict(current_output, D, [width(0)])),
    ws_send(WS, text(S)).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   POST /say
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

say_handler(Request) :-
    guarded(Request, say_request(Request)).

say_request(Request) :-
    catch(http_read_json_dict(Request, In, [value_string_as(string)]), _, fail),
    is_dict(In), get_dict(text, In, Text0), string(Text0), !,
    (   get_dict(answer, In, true) -> Answer = true ; Answer = false ),
    split_string(Text0, "", " \t\r\n", [Text]),
    say(Answer, Text, Reply),
    reply_json_dict(Reply, [width(0)]).
say_request(_) :-
    reply_json_dict(_{status: "error", answer: "POST /say wants a JSON object {\"text\": \"...\"}"},
                    [width(0), status(400)]).

%   The reply of one POST /say.
say(true, Text, Reply) :- !,
    (   with_mutex(web_say, ( retract(pending_(AQ)), message_queue_create(RQ),
                              retractall(reply_to_(_)), assertz(reply_to_(RQ)) ))
    ->  thread_send_message(AQ, answer(Text)),
        await(RQ, Reply)
    ;   Reply = _{status: "error", answer: "No question is waiting for an answer."}
    ).
say(false, Text, Reply) :-
    (   with_mutex(web_say, ( \+ pending_(_), \+ reply_to_(_),
                              message_queue_create(RQ), assertz(reply_to_(RQ)) ))
    ->  thread_create(worker(Text), _, [detached(true)]),
        await(RQ, Reply)
    ;   pending_(_)
    ->  Reply = _{status: "error",
                  answer: "A question is waiting for its answer: send it with \"answer\": true."}
    ;   Reply = _{status: "error", answer: "Another request from the web is running; try again when it is done."}
    ).

%   The worker's next word for this POST: a question or the end.
await(RQ, Reply) :-
    (   thread_get_message(RQ, M, [timeout(3600)])
    ->  true
    ;   M = timeout
    ),
    catch(message_queue_destroy(RQ), _, true),
    reply_of(M, Reply).

reply_of(question(Q, Out), _{status: "question", question: Q, answer: Out, world: W}) :-
    web_world_json(W).
reply_of(done(Status, Out), _{status: Status, answer: Out, world: W}) :-
    web_world_json(W).
reply_of(timeout, _{status: "error", answer: "The request is still running; the events show it."}).

%   The worker: one request, under the request mutex, with its output
%   both collected for the reply and shown on the terminal.
worker(Text) :-
    set_output(user_output),            % not the POST's own stream: it ends first
    set_input(user_input),
    assertz(worker_),
    retractall(out_(_)), assertz(out_("")),
    (   acquire(120)
    ->  call_cleanup(run_captured(Text, Status), mutex_unlock(rvg_request))
    ;   Status = "error",
        retractall(out_(_)),
        assertz(out_("The shell is busy with a request (or a question of its own); try again."))
    ),
    with_mutex(web_say, ( retract(reply_to_(RQ)) -> true ; RQ = none )),
    retract(out_(Out)),
    (   RQ == none -> true ; catch(thread_send_message(RQ, done(Status, Out)), _, true) ),
    broadcast(_{type: "answer", text: Out, source: "web"}),
    world_changed.

%   The request mutex, waited for at most Seconds (a shell question may
%   hold it while it waits for the person at the terminal).
acquire(Seconds) :-
    get_time(T0), Deadline is T0 + Seconds,
    acquire_(Deadline).
acquire_(Deadline) :-
    (   mutex_trylock(rvg_request) -> true
    ;   get_time(T), T < Deadline, sleep(0.05), acquire_(Deadline)
    ).

run_captured(Text, Status) :-
    format(user_output, "~nweb> ~s~n", [Text]), flush_output(user_output),
    open_prolog_stream(web, write, S, []),
    set_stream(S, buffer(line)),
    setup_call_cleanup(set_output(S),
                       catch(run_text(Text, Status0), E,
                             ( message_to_text(E, M), format("Internal error: ~w~n", [M]),
                               Status0 = failed )),
                       ( flush_output(S), set_output(user_output), close(S) )),
    status_json(Status0, Status),
    redisplay.

status_json(ok, "ok") :- !.
status_json(failed, "failed") :- !.
status_json(_, "error").

message_to_text(E, T) :-
    catch(message_to_codes(E, T), _, term_string(E, T)).
message_to_codes(E, T) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(string(T), print_message_lines(current_output, '', Lines)).

%   The prolog stream's callbacks: the output goes to the reply and to
%   the terminal.
stream_write(_, String) :-
    write(user_output, String), flush_output(user_output),
    (   retract(out_(S0)) -> true ; S0 = "" ),
    string_concat(S0, String, S),
    assertz(out_(S)).
stream_close(_).

%   One line, as the shell runs it: "?- Goal" lines go to Pragma's goal
%   runner (when allowed), anything else is parsed by rvg's parser and
%   goes to pragma_line/2.  Where there is no parser (the planner
%   toplevel) English is refused.
run_text(Text, Status) :-
    (   sub_string(Text, 0, 2, _, "?-")
    ->  sub_string(Text, 2, _, 0, G0),
        split_string(G0, "", " .\n", [G]),
        (   setting(goal_lines, true)
        ->  pragma_goal_text(G, Status)
        ;   format("Lines starting \"?-\" are Prolog goals; they run only when rvg is started with --prolog.~n"),
            Status = failed
        )
    ;   Text == ""
    ->  Status = ok
    ;   catch(rvg_c:parse_line(Text, Input), error(existence_error(procedure, _), _), fail)
    ->  pragma_line(Input, Status0),
        (   Status0 == quit
        ->  format("(\"quit\" from the web view does not end rvg: type it in the shell.)~n"),
            Status = failed
        ;   Status = Status0
        )
    ;   format("English needs the rvg shell (its parser is in C); here send Prolog goals as \"?- Goal\".~n"),
        Status = failed
    ).

%   The shell's prompt again, after a web request wrote over it (rvg's
%   libedit; nothing in the planner toplevel).
redisplay :-
    catch(rvg_c:redisplay, error(existence_error(procedure, _), _), true).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Questions back
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   Both kinds of question (Pragma's which?/create? and the planner's
%   y/n) read through web_reader/3 while the server runs: a web worker's
%   question goes to the page, anyone else's to the reader there was.
install_readers :-
    pragma_line_reader(P), ask_reader(A),
    retractall(prev_reader_(_, _)),
    assertz(prev_reader_(pragma, P)), assertz(prev_reader_(ask, A)),
    pragma_set_line_reader(web:web_reader(pragma)),
    ask_set_reader(web:web_reader(ask)).

restore_readers :-
    (   retract(prev_reader_(pragma, P)) -> pragma_set_line_reader(P) ; true ),
    (   retract(prev_reader_(ask, A)) -> ask_set_reader(A) ; true ).

web_reader(Which, Prompt, Line) :-
    (   worker_
    ->  web_question(Prompt, Line)
    ;   prev_reader_(Which, R), R \== none
    ->  call(R, Prompt, Line)
    ;   format("~w", [Prompt]), flush_output,
        read_line_to_string(user_input, Line)
    ).

web_question(Prompt, Line) :-
    flush_output,
    with_mutex(web_say, ( retract(reply_to_(RQ)) -> true ; RQ = none )),
    (   retract(out_(Out)) -> true ; Out = "" ),
    assertz(out_("")),
    normalize_space(string(Q), Prompt),
    message_queue_create(AQ),
    with_mutex(web_say, assertz(pending_(AQ))),
    (   RQ == none -> true ; catch(thread_send_message(RQ, question(Q, Out)), _, true) ),
    setting(answer_timeout, T),
    (   thread_get_message(AQ, answer(A), [timeout(T)])
    ->  Line = A
    ;   with_mutex(web_say, ( retract(pending_(AQ)) -> Late = false ; Late = true )),
        (   Late == true, thread_get_message(AQ, answer(A), [timeout(5)])
        ->  Line = A
        ;   format(user_output, "(no answer from the web view in ~w s)~n", [T]),
            Line = end_of_file
        )
    ),
    catch(message_queue_destroy(AQ), _, true),
    (   Line == end_of_file -> true
    ;   format("~w~s~n", [Prompt, Line])
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The request mutex outside rvg
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  web_serialised(:Goal) is nondet.
%
%   Goal with the request mutex held, the way rvg's shell runs a line;
%   the planner toplevel's own queries run so while the server runs
%   (user:expand_query/4 below), so that a web request never changes
%   the world in the middle of one.
web_serialised(G) :-
    setup_call_cleanup(mutex_lock(rvg_request), G, mutex_unlock(rvg_request)).

:- multifile user:expand_query/4.
user:expand_query(G, web:web_serialised(G), B, B) :-
    server_(_, _, _, _, _),
    callable(G),
    G \== end_of_file,                  % the toplevel's end of input
    G \= web:web_serialised(_).
