/*  checks.pl -- the web view's HTTP API and events, against a running
    rvg --web (tests/web/run.sh starts it, on tmsim, from the built-in
    world).

        swipl tests/web/checks.pl URL

    URL is the one rvg printed (http://127.0.0.1:PORT/?token=T).  The
    checks: GET /world.json is the planner's world (this process loads the
    planner offline and compares, part by part); requests without the
    token, with a wrong one, or from another Origin get 403 (the page,
    /world.json, /say, /events); static names outside the two folders
    are 404; then, with the event stream open, POST /say "put part1 on
    part3" answers ok with the new world, the stream shows task_started,
    motion events whose frames are links, pose, world and task_done in
    that order, and /world.json is what the planner gives for
    putOn(part1, part3) offline.  One line per failed check; exit 1.
*/

:- use_module(library(sgml)).
:- use_module(library(occurs)).
:- use_module(library(http/http_open)).
:- use_module(library(http/http_client)).
:- use_module(library(http/http_json)).
:- use_module(library(http/json)).
:- use_module(library(http/websocket)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).

:- create_prolog_flag(rvg_embedded, true, []).
:- prolog_load_context(directory, D),
   atom_concat(D, '/../../prolog/planner', P), use_module(P),
   atom_concat(D, '/../../prolog/world', W), use_module(W).

:- initialization(main, main).

:- use_module(tally).

main :-
    tally_prefix('web checks'),
    current_prolog_flag(argv, [URL]),
    sub_atom(URL, B, _, A, '/?token='), !,
    sub_atom(URL, 0, B, _, Base), sub_atom(URL, _, A, 0, Tok),
    refusals(Base, Tok),
    world_checks(Base, Tok, before),
    events_checks(Base, Tok),
    tally_halt.

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   http_open/3 has no option for a list of extra headers: request_header
%   options one by one.
status_with(URL, Hs, Code) :-
    findall(request_header(K=V), member(K=V, Hs), Os),
    append(Os, [status_code(Code)], Opts),
    http_open(URL, In, Opts), read_string(In, _, _), close(In).

post_status(URL, Hs, Body, Code) :-
    findall(request_header(K=V), member(K=V, Hs), Os),
    append(Os, [status_code(Code), post(json(Body))], Opts),
    http_open(URL, In, Opts), read_string(In, _, _), close(In).

refusals(Base, Tok) :-
    atom_concat(Base, '/world.json', W),
    atom_concat(Base, '/say', Say),
    atom_concat(Base, '/', Page),
    format(atom(PageTok), "~w/?token=~w", [Base, Tok]),
    format(atom(Own), "~w", [Base]),
    check('world.json without the token is 403', status_with(W, [], 403)),
    check('world.json with a wrong token is 403', status_with(W, ['X-RVG-Token'=wrongtoken123], 403)),
    check('world.json with the token header is 200', status_with(W, ['X-RVG-Token'=Tok], 200)),
    check('world.json with the token cookie is 200', ( format(atom(C), "rvg_token=~w", [Tok]), status_with(W, ['Cookie'=C], 200) )),
    check('world.json from another origin is 403',
          status_with(W, ['X-RVG-Token'=Tok, 'Origin'='http://evil.example'], 403)),
    check('world.json from our own origin is 200', status_with(W, ['X-RVG-Token'=Tok, 'Origin'=Own], 200)),
    check('the page without the token is 403', status_with(Page, [], 403)),
    check('the page with ?token= is 200', status_with(PageTok, [], 200)),
    check('the page from another origin is 403', status_with(PageTok, ['Origin'='http://evil.example'], 403)),
    check('POST /say without the token is 403 (and does nothing)',
          post_status(Say, [], _{text: "put part2 on part3"}, 403)),
    check('POST /say from another origin is 403',
          post_status(Say, ['X-RVG-Token'=Tok, 'Origin'='http://evil.example'], _{text: "put part2 on part3"}, 403)),
    check('the /events websocket from another origin is refused',
          ws_refused(Base, ['X-RVG-Token'=Tok, 'Origin'='http://evil.example'])),
    check('the /events websocket without the token is refused', ws_refused(Base, [])),
    check('static three.min.js is served', ( atom_concat(Base, '/static/three.min.js', S1), status_with(S1, [], 200) )),
    check('static OrbitControls.js is served', ( atom_concat(Base, '/static/OrbitControls.js', S2), status_with(S2, [], 200) )),
    check('static ../web.pl is 404', ( atom_concat(Base, '/static/..%2fweb.pl', S3), status_with(S3, [], 404) )),
    check('static web.pl is 404', ( atom_concat(Base, '/static/web.pl', S4), status_with(S4, [], 404) )),
    check('cell.svg without the token is 403', ( atom_concat(Base, '/cell.svg', SV0), status_with(SV0, [], 403) )),
    check('cell.svg is an SVG picture of every part', ( atom_concat(Base, '/cell.svg', SV), svg_parts(SV, Tok) )),
    check('nothing moved while refusing', ( world_json(Base, Tok, J), part_on(J, "part2", "table") )).

%   GET /cell.svg parses as XML, its root is svg, and it names each part
%   of the built-in world (the picture's contents are svg.pl's tests).
svg_parts(URL, Tok) :-
    http_open(URL, In, [request_header('X-RVG-Token'=Tok), status_code(200)]),
    call_cleanup(load_structure(In, Doc, [dialect(xml), space(remove)]), close(In)),
    memberchk(element(svg, _, Body), Doc),
    forall(member(P, [part1, part2, part3]),
           ( sub_term(T, Body), atom(T), sub_atom(T, 0, _, _, P) -> true )).


ws_refused(Base, Hs) :-
    ws_url(Base, WU),
    findall(request_header(K=V), member(K=V, Hs), Os),
    catch(( http_open_websocket(WU, WS, Os), ws_close(WS, 1000, "") , R = opened ), _, R = refused),
    R == refused.

ws_url(Base, WU) :-
    atom_concat('http://', HP, Base), atomic_list_concat(['ws://', HP, '/events'], WU).

world_json(Base, Tok, J) :-
    atom_concat(Base, '/world.json', W),
    http_open(W, In, [request_header('X-RVG-Token'=Tok)]),
    json_read_dict(In, J, [value_string_as(string)]), close(In).

part_on(J, Name, On) :-
    member(P, J.parts), P.name == Name, !, P.on == On.

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   /world.json is the planner's world: here, the same world computed
%   offline (before: the built-in one; after: with putOn(part1,part3)).
world_checks(Base, Tok, When) :-
    world_json(Base, Tok, J),
    current_world(W),
    check(When-'world.json has every part of the planner, in order',
          ( world_objects(W, Ns), maplist(atom_string, Ns, Ss),
            maplist(key(name), J.parts, Ss) )),
    forall(world_object(W, N, Loc, [Pi,R,G], Feat),
           ( atom_string(N, NS), member(P, J.parts), P.name == NS, !,
             check(When-N-location, close_to(P.location, Loc, 0.01)),
             check(When-N-orientation, close_to([P.orientation.pitch, P.orientation.roll, P.orientation.grip], [Pi,R,G], 0.01)),
             check(When-N-size, close_to(P.size, Feat, 0.0)),
             check(When-N-box, ( world_object_box(W, N, box(A,B,C,D,E,F)), close_to(P.box, [A,B,C,D,E,F], 0.01) )),
             check(When-N-attributes, ( world_object_attrs(W, N, As),
                                        forall(member(K-V, As), ( get_dict(K, P.attributes, V1), atom_string(V, V1) )) ))
           )),
    check(When-'the arm is where the planner puts it',
          ( world_arm(W, [X,Y,Z], [Pi,R,G]), A = J.arm.point,
            close_to([A.x,A.y,A.z,A.pitch,A.roll,A.grip], [X,Y,Z,Pi,R,G], 0.05) )),
    check(When-'the arm has links from CALC', ( L = J.arm.links, is_dict(L), length(L.tip, 3), length(L.fingers, 2) )),
    check(When-'holding', ( world_held(W, H), ( H == nothing -> J.arm.holding == null ; atom_string(H, J.arm.holding) ) )),
    check(When-'units and stacks', ( J.units.length == "inch", J.stacks.clear == [2,-5,0] )).

same_pose(P, Q) :-
    close_to([P.x,P.y,P.z,P.pitch,P.roll,P.grip], [Q.x,Q.y,Q.z,Q.pitch,Q.roll,Q.grip], 0.01).

close_to(As, Bs, Tol) :-
    length(As, N), length(Bs, N),
    maplist([A, B]>>(abs(A - B) =< Tol + 1.0e-9), As, Bs).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

events_checks(Base, Tok) :-
    ws_url(Base, WU),
    http_open_websocket(WU, WS, [request_header('X-RVG-Token'=Tok)]),
    receive(WS, Hello),
    check('the stream starts with hello and the world', ( Hello.type == "hello", is_list(Hello.world.parts) )),
    atom_concat(Base, '/say', Say),
    get_time(T0),
    http_post(Say, json(_{text: "put part1 on part3"}), Reply,
              [request_header('X-RVG-Token'=Tok), json_object(dict), value_string_as(string)]),
    get_time(T1),
    format("web checks: put part1 on part3 took ~2f s on tmsim~n", [T1 - T0]),
    check('POST /say answers ok', Reply.status == "ok"),
    check('the answer is what the shell prints (OK.)', sub_string(Reply.answer, _, _, _, "OK.")),
    check('the answer carries the new world', part_on(Reply.world, "part1", "part3")),
    events_until(WS, "task_done", Es),
    catch(ws_close(WS, 1000, "done"), _, true),
    maplist(key(type), Es, Types),
    check('the events: task_started first', Types = ["task_started"|_]),
    check('the events: motions, poses, worlds, say lines', ( memberchk("motion", Types), memberchk("pose", Types),
                                                             memberchk("world", Types), memberchk("say", Types) )),
    check('the events end with task_done', last(Types, "task_done")),
    include(typed("motion"), Es, Ms),
    length(Ms, NM),
    check('several motions (at least 6)', NM >= 6),
    check('every motion has 2 or more frames, each a links object',
          forall(member(M, Ms), ( length(M.frames, NF), NF >= 2,
                                  forall(member(F, M.frames), ( length(F.wrist, 3), length(F.fingers, 2) )) ))),
    check('a motion starts where the one before ended',
          forall(append(_, [M1, M2|_], Ms), same_pose(M1.to, M2.from))),
    check('a motion has a duration', forall(member(M, Ms), M.duration_ms > 0)),
    check('the last world event has part1 on part3',
          ( include(typed("world"), Es, Ws), last(Ws, LW), part_on(LW.world, "part1", "part3") )),
    check('world events count up (seq)',
          ( include(typed("world"), Es, Ws2), maplist(key(world), Ws2, WDs), maplist(key(seq), WDs, Seqs),
            msort(Seqs, Seqs), Seqs = [_|_] )),
    planner:autoAnswer(yes),
    with_output_to(string(_), planner:putOn(part1, part3)),
    world_checks(Base, Tok, after).

%   (Dict access in a yall lambda is expanded outside it: helpers.)
key(K, D, V) :- get_dict(K, D, V).
typed(T, D) :- get_dict(type, D, T).

receive(WS, D) :-
    ws_receive(WS, M, [format(json), value_string_as(string)]),
    (   M.opcode == text -> D = M.data ; receive(WS, D) ).

events_until(WS, Type, [E|Es]) :-
    receive(WS, E),
    (   E.type == Type -> Es = [] ; events_until(WS, Type, Es) ).
