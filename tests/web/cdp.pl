/*  cdp.pl -- a small client of Chromium's DevTools protocol, for the web
    view's browser test (tests/web/browser.pl).

    Chromium started with --remote-debugging-port writes the port and
    its own websocket's path to DevToolsActivePort; a page made there
    has a websocket of its own, which takes
    {"id":N, "method":M, "params":P} and answers {"id":N, "result":R}
    (or "error"), with the domains' events ({"method":M, "params":P}) in
    between.  cdp_call/4 sends one command and waits for its answer,
    keeping every event that came before it; cdp_events/3 gives those.
*/

:- module(cdp,
          [ cdp_connect/2,                % +DevToolsActivePortFile, -Conn
            cdp_close/1,                  % +Conn
            cdp_call/4,                   % +Conn, +Method, +Params, -Result
            cdp_eval/3,                   % +Conn, +Expression, -Value
            cdp_events/3                  % +Conn, +Method, -ParamsList
          ]).
:- use_module(library(http/websocket)).
:- use_module(library(http/http_stream)).   % chunked: requests go as HTTP/1.1, as Chromium wants
:- use_module(library(readutil)).
:- use_module(library(http/json)).
:- use_module(library(error)).
:- use_module(library(lists)).

:- dynamic event_/3, next_id_/2.

%!  cdp_connect(+DevToolsActivePort, -Conn) is det.
%
%   A new page of the browser whose DevToolsActivePort file (in its
%   --user-data-dir) is given: its first line is the port, its second
%   the browser's websocket path.  The page is made with
%   Target.createTarget on the browser's socket, then driven on its own.
cdp_connect(File, cdp(WS)) :-
    must_be(atom, File),
    read_file_to_string(File, S, []),
    split_string(S, "\n", " \r", [PortS, Path|_]),
    format(atom(BU), "ws://127.0.0.1:~s~s", [PortS, Path]),
    http_open_websocket(BU, BWS, []),
    retractall(next_id_(BWS, _)), assertz(next_id_(BWS, 1)),
    cdp_call(cdp(BWS), "Target.createTarget", _{url: "about:blank"}, R),
    cdp_close(cdp(BWS)),
    format(atom(PU), "ws://127.0.0.1:~s/devtools/page/~s", [PortS, R.targetId]),
    http_open_websocket(PU, WS, []),
    retractall(next_id_(WS, _)), assertz(next_id_(WS, 1)).

cdp_close(cdp(WS)) :-
    catch(ws_close(WS, 1000, "done"), _, true),
    retractall(event_(WS, _, _)).

%!  cdp_call(+Conn, +Method, +Params, -Result) is det.
%
%   Throws cdp_error(Method, Error) when the browser refuses the command.
cdp_call(cdp(WS), Method, Params, Result) :-
    retract(next_id_(WS, Id)), Id1 is Id + 1, assertz(next_id_(WS, Id1)),
    with_output_to(string(S), json_write_dict(current_output, _{id: Id, method: Method, params: Params}, [width(0)])),
    ws_send(WS, text(S)),
    await(WS, Id, Method, Result).

await(WS, Id, Method, Result) :-
    ws_receive(WS, M, [format(json), value_string_as(string)]),
    (   M.opcode == close
    ->  throw(error(cdp_closed(Method), _))
    ;   D = M.data, is_dict(D)
    ->  (   get_dict(id, D, Id)
        ->  (   get_dict(error, D, E) -> throw(cdp_error(Method, E))
            ;   get_dict(result, D, Result) -> true
            ;   Result = _{}
            )
        ;   get_dict(method, D, EM)
        ->  ( get_dict(params, D, P) -> true ; P = _{} ),
            assertz(event_(WS, EM, P)),
            await(WS, Id, Method, Result)
        ;   await(WS, Id, Method, Result)
        )
    ;   await(WS, Id, Method, Result)
    ).

%!  cdp_eval(+Conn, +Expression, -Value) is det.
%
%   Value of a JavaScript expression (by value: JSON); a thrown
%   exception is cdp_exception(Text).
cdp_eval(C, Expr, V) :-
    cdp_call(C, "Runtime.evaluate", _{expression: Expr, returnByValue: true, awaitPromise: true}, R),
    (   get_dict(exceptionDetails, R, X)
    ->  ( get_dict(exception, X, Ex), get_dict(description, Ex, T) -> true ; T = X.text ),
        throw(cdp_exception(T))
    ;   ( get_dict(value, R.result, V) -> true ; V = null )
    ).

%!  cdp_events(+Conn, +Method, -Params) is det.  The events so far.
cdp_events(cdp(WS), Method, Ps) :-
    findall(P, event_(WS, Method, P), Ps).
