/*  browser.pl -- the web view in headless Chromium, driven over the
    DevTools protocol (cdp.pl).

        swipl tests/web/browser.pl DEVTOOLSACTIVEPORT URL OUTDIR

    Loads the page at URL, waits until it shows the world, screenshots it
    (OUTDIR/before.png), types "put part1 on part3" into its text box,
    waits until the answer and the world have come back and every motion
    has been played, screenshots again (after.png); then "pick up the
    cube" (a question back: which one?) answered "the green one" in the
    same box (dialogue.png).  For each screenshot it writes, to
    OUTDIR/shots.json, where the page's renderer puts each part's top
    centre and the arm's joints (cell.project) and the colour each part
    is drawn in, for png_check.py.  It fails (exit 1) on a console error
    or exception, a request to any host but 127.0.0.1, or a page that
    never settles.
*/

:- use_module(cdp).
:- use_module(library(http/json)).
:- use_module(library(base64)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- initialization(main, main).

main :-
    current_prolog_flag(argv, [DevTools, URL, Out]),
    cdp_connect(DevTools, C),
    forall(member(D, ["Network.enable", "Runtime.enable", "Log.enable", "Page.enable"]),
           cdp_call(C, D, _{}, _)),
    cdp_call(C, "Emulation.setDeviceMetricsOverride",
             _{width: 1240, height: 640, deviceScaleFactor: 1, mobile: false}, _),
    cdp_call(C, "Page.navigate", _{url: URL}, _),
    settle(C, "true", 20),
    shot(C, Out, before, S1),
    type_line(C, "put part1 on part3"),
    settle(C, "rvgPage.world().parts.some(p => p.name === 'part1' && p.on === 'part3') && /OK\\./.test(document.getElementById('dialogue').textContent)", 40),
    shot(C, Out, after, S2),
    type_line(C, "pick up the cube"),
    settle(C, "/which\\?/.test(document.getElementById('dialogue').textContent)", 20),
    type_line(C, "the green one"),
    settle(C, "rvgPage.world().arm.holding === 'part2'", 40),
    shot(C, Out, dialogue, S3),
    problems(C, Problems),
    cdp_close(C),
    directory_file_path(Out, 'shots.json', JF),
    setup_call_cleanup(open(JF, write, S),
                       json_write_dict(S, _{shots: [S1, S2, S3]}, [width(0)]),
                       close(S)),
    (   Problems == []
    ->  format("browser: the page loaded, took two requests and a question, no console error, no request off the machine~n")
    ;   forall(member(P, Problems), format("browser FAILED: ~w~n", [P])),
        halt(1)
    ).

%   Until the page shows everything it was sent (rvgPage.idle()) and
%   Cond holds, for at most Secs seconds.
settle(C, Cond, Secs) :-
    get_time(T0), Deadline is T0 + Secs,
    format(string(E), "!!(window.rvgPage && rvgPage.idle() && (~s))", [Cond]),
    settle_(C, E, Deadline, Cond).
settle_(C, E, Deadline, Cond) :-
    catch(cdp_eval(C, E, V), cdp_exception(_), V = false),
    (   V == true
    ->  sleep(0.3),                      % the last frame drawn
        cdp_eval(C, E, V2),
        ( V2 == true -> true ; settle_(C, E, Deadline, Cond) )
    ;   get_time(T), T < Deadline
    ->  sleep(0.1), settle_(C, E, Deadline, Cond)
    ;   format("browser FAILED: the page did not settle on ~s~n", [Cond]),
        problems(C, Ps), forall(member(P, Ps), format("  ~w~n", [P])),
        halt(1)
    ).

type_line(C, Text) :-
    atom_json_term(J, Text, [as(string)]),
    format(string(E), "(function(){var i=document.getElementById('text'); i.value=~w; document.getElementById('say').requestSubmit(); return true;})()", [J]),
    cdp_eval(C, E, _).

%   The screenshot and what the page says is where in it.
shot(C, Out, Name, _{file: F, parts: Parts, arm: Arm, webgl: GL}) :-
    cdp_call(C, "Page.captureScreenshot", _{format: "png"}, R),
    base64(Bytes, R.data),                % one char per byte
    file_name_extension(Name, png, Base),
    directory_file_path(Out, Base, F0), atom_string(F0, F),
    setup_call_cleanup(open(F0, write, S, [type(binary)]), write(S, Bytes), close(S)),
    cdp_eval(C, "(function(){var c=rvgPage.cell, r=document.getElementById('view').getBoundingClientRect(), w=rvgPage.world();function at(p){var q=c.project(p);return {x:r.left+q.x,y:r.top+q.y};} var arm={}, L=w.arm.links; function mix(a,b,f){return [a[0]+f*(b[0]-a[0]),a[1]+f*(b[1]-a[1]),a[2]+f*(b[2]-a[2])];} if (L) { arm.wrist=at(L.wrist); arm.forearm=at(mix(L.elbow,L.wrist,0.6)); arm.hand=at(mix(L.wrist,L.tip,0.3)); } return {webgl: RVGCell.webgl(), arm: arm, parts: w.parts.filter(function(p){return p.on!=='gripper';}).map(function(p){var b=p.box, z=b[5], cx=p.location[0], cy=p.location[1], dx=(b[1]-b[0])/4, dy=(b[3]-b[2])/4; return {name:p.name, rgb:RVGCell.colourOf(p.colour), top: at([cx,cy,z]), covered: w.parts.some(function(q){return q.on===p.name;}), samples: [[cx-dx,cy-dy],[cx+dx,cy-dy],[cx-dx,cy+dy],[cx+dx,cy+dy]].map(function(c){return at([c[0],c[1],z]);})};})};})()", V),
    Parts = V.parts, Arm = V.arm, GL = V.webgl.

%   Console errors, exceptions, and requests that leave 127.0.0.1.
problems(C, Ps) :-
    cdp_events(C, "Runtime.exceptionThrown", Xs),
    findall(exception(T), ( member(X, Xs), T = X.exceptionDetails.text ), P1),
    cdp_events(C, "Runtime.consoleAPICalled", Cs),
    findall(console_error(A), ( member(X, Cs), memberchk(X.type, ["error", "assert"]), A = X.args ), P2),
    cdp_events(C, "Log.entryAdded", Ls),
    findall(log_error(T), ( member(X, Ls), X.entry.level == "error", T = X.entry.text ), P3),
    cdp_events(C, "Network.requestWillBeSent", Rs),
    findall(off_machine(U), ( member(X, Rs), U = X.request.url, \+ local_url(U) ), P4),
    (   Rs == [] -> P5 = [no_requests_seen] ; P5 = [] ),
    append([P1, P2, P3, P4, P5], Ps).

local_url(U) :- sub_string(U, 0, _, _, "http://127.0.0.1:"), !.
local_url(U) :- sub_string(U, 0, _, _, "ws://127.0.0.1:"), !.
local_url(U) :- sub_string(U, 0, _, _, "data:"), !.
