/*  test_svg.pl -- the picture of the cell (issue 10, item 3): the SVG is
    parsed with library(sgml) and checked against the world it draws: a
    shape per part per view, in the part's colour, at the scale, a roll of
    90 turning the footprint; labels; the grid's numbers where the
    inches are; the arm's lines at its links; the held part at the
    fingers; escaping of odd names; and world(svg(File))'s refusals.  */
:- use_module(util).
:- use_module(library(sgml)).
:- use_module(library(xpath)).
:- use_module(library(readutil)).
:- use_module(library(process)).
:- use_module(library(filesex)).
:- use_module('../../prolog/svg').
:- use_module('../../prolog/world').
:- use_module('../../prolog/worldfile').

dom(Text, DOM) :-
    setup_call_cleanup(open_string(Text, S), load_xml(stream(S), DOM, [space(remove)]), close(S)).

%   The picture of a world file, with the arm's links from CALC (or none).
file_picture(Rel, DOM, W, Links) :-
    repo_path(Rel, F),
    capture(planner:initialize(F), _),
    planner:current_world(W),
    links_of(W, Links),
    world_svg(W, Links, Text),
    dom(Text, DOM).

links_of(W, Links) :-
    (   world_arm(W, [X,Y,Z], [P,R,G]), robot:robot_available
    ->  robot:robot_links(p(X,Y,Z,P,R,G), Links)
    ;   Links = none
    ).

num(DOM, Attr, N) :- xpath_chk(DOM, //svg(@Attr), A), atom_number(A, N).
attr_num(E, Attr, N) :- E = element(_, As, _), memberchk(Attr=A, As), atom_number(A, N).

view(DOM, Id, V, Ox, Oy) :-
    xpath_chk(DOM, //g(@id=Id, @class=view), V),
    attr_num(V, 'data-ox', Ox), attr_num(V, 'data-oy', Oy).

close_to(A, B) :- abs(A - B) < 1.0e-3.

%   The one rect of part N in view V.
part_rect(V, N, R) :-
    findall(E, ( xpath(V, //rect(@'data-name'=N), E) ), [R]).

rect_is(R, X, Y, Wd, H) :-
    attr_num(R, x, X1), attr_num(R, y, Y1), attr_num(R, width, W1), attr_num(R, height, H1),
    close_to(X, X1), close_to(Y, Y1), close_to(Wd, W1), close_to(H, H1).

line_of(V, Link, L) :- xpath_chk(V, //line(@'data-link'=Link), L).

line_is(L, [X1,Y1], [X2,Y2]) :-
    attr_num(L, x1, A1), attr_num(L, y1, B1), attr_num(L, x2, A2), attr_num(L, y2, B2),
    close_to(X1, A1), close_to(Y1, B1), close_to(X2, A2), close_to(Y2, B2).

top(Ox, Oy, S, [X,Y,_], [PX,PY]) :- PX is Ox + X*S, PY is Oy - Y*S.
side(Ox, Oy, S, [X,_,Z], [PX,PY]) :- PX is Ox + X*S, PY is Oy - Z*S.

texts(V, Ts) :- findall(T, xpath(V, //text(text), T), Ts).

:- begin_tests(svg, [setup(reset_planner), cleanup(reset_planner)]).

%   tests/worlds/rotated.pl: part3 (4 x 2 x 1, roll 90) at [8,0,0] covers
%   x 7..9, y -2..2; part1 (1 in) at [8,1.5,1] on it; part2 (1.5 in) at
%   [5,-5,0].  Computed here from the file's numbers, not by world.pl.
test(each_part_a_shape_per_view_at_the_scale_rotation_included) :-
    file_picture('tests/worlds/rotated.pl', DOM, _, _),
    num(DOM, 'data-scale', S), assertion(S =:= 20),
    view(DOM, top, T, TOx, TOy), view(DOM, side, Sd, SOx, SOy),
    forall(member(N-box(X0,X1,Y0,Y1,Z0,Z1)-Col,
                  [ part3-box(7,9,-2,2,0,1)-blue,
                    part1-box(7.5,8.5,1,2,1,2)-red,
                    part2-box(4.25,5.75,-5.75,-4.25,0,1.5)-green ]),
           ( part_rect(T, N, RT),
             TX is TOx + X0*S, TY is TOy - Y1*S, TW is (X1-X0)*S, TH is (Y1-Y0)*S,
             assertion(rect_is(RT, TX, TY, TW, TH)),
             part_rect(Sd, N, RS),
             SX is SOx + X0*S, SY is SOy - Z1*S, SH is (Z1-Z0)*S,
             assertion(rect_is(RS, SX, SY, TW, SH)),
             assertion(xpath(RT, /self(@fill=Col), _)),
             assertion(xpath(RS, /self(@fill=Col), _)),
             assertion(xpath(T, //text(@'data-name'=N, text), N)),
             assertion(xpath(Sd, //text(@'data-name'=N, text), N)) )).

%   The ruler: the numbers of the grid are inches at the drawing's scale,
%   in both views, and the scale is written.
test(the_grid_is_numbered_in_inches_where_the_inches_are) :-
    file_picture('tests/worlds/rotated.pl', DOM, _, _),
    num(DOM, 'data-scale', S),
    view(DOM, top, T, TOx, TOy), view(DOM, side, Sd, _, SOy),
    forall(member(I, [0, 2, 8]),
           ( atom_number(IA, I),
             xpath_chk(T, //text(@'data-axis'=x, @'data-in'=IA), TX), attr_num(TX, x, PX),
             assertion(close_to(PX, TOx + I*S)),
             xpath_chk(T, //text(@'data-axis'=y, @'data-in'=IA), TY), attr_num(TY, y, PY),
             assertion(close_to(PY, TOy - I*S + 4)),
             assertion(xpath(T, //text(@'data-in'=IA, text), IA)),
             xpath_chk(Sd, //text(@'data-axis'=z, @'data-in'=IA), TZ), attr_num(TZ, y, PZ),
             assertion(close_to(PZ, SOy - I*S + 4)) )),
    texts(DOM, Ts),
    assertion(( member(Tx, Ts), sub_atom(Tx, 0, _, _, 'Scale: 20 px = 1 inch') )),
    texts(T, TTs),
    assertion(( member(Tx2, TTs), sub_atom(Tx2, _, _, _, 'the robot\'s left') )).

test(the_stack_spots_are_marked) :-
    file_picture('tests/worlds/appendix_a.pl', DOM, _, _),
    num(DOM, 'data-scale', S),
    view(DOM, top, T, Ox, Oy),
    forall(member(K-[X,Y], [clear-[2,-5], collide-[2,5]]),
           ( xpath_chk(T, //g(@'data-stack'=K), G),
             xpath_chk(G, //circle, C), attr_num(C, cx, CX), attr_num(C, cy, CY),
             assertion(close_to(CX, Ox + X*S)), assertion(close_to(CY, Oy - Y*S)),
             atom_concat(K, ' stack', Label),
             assertion(xpath(G, //text(text), Label)) )),
    view(DOM, side, Sd, _, _),
    assertion(xpath(Sd, //g(@'data-stack'=clear), _)),
    assertion(xpath(Sd, //g(@'data-stack'=collide), _)).

%   The arm from the links, in both views; the held part at the fingers.
test(the_arm_at_its_links_and_the_held_part_at_the_gripper, [condition(robot:robot_available)]) :-
    repo_path('tests/worlds/rotated.pl', F),
    capture(( planner:initialize(F), planner:fetch(part1) ), _),
    planner:current_world(W),
    assertion(world_held(W, part1)),
    links_of(W, Links),
    Links = links(B, Sh, E, Wr, Tip, F1, F2, _),
    world_svg(W, Links, Text), dom(Text, DOM),
    num(DOM, 'data-scale', S),
    view(DOM, top, T, TOx, TOy), view(DOM, side, Sd, SOx, SOy),
    forall(member(Map-V, [top(TOx, TOy, S)-T, side(SOx, SOy, S)-Sd]),
           ( maplist([P, Q]>>call(Map, P, Q), [B, Sh, E, Wr, Tip, F1, F2], [PB, PS, PE, PW, PT, P1, P2]),
             line_of(V, column, LC), assertion(line_is(LC, PB, PS)),
             line_of(V, upper_arm, LU), assertion(line_is(LU, PS, PE)),
             line_of(V, forearm, LF), assertion(line_is(LF, PE, PW)),
             line_of(V, hand, LH), LH = element(_, HAs, _), memberchk(x1=_, HAs),
             attr_num(LH, x1, HX1), attr_num(LH, y1, HY1), PW = [WX, WY],
             assertion(( close_to(HX1, WX), close_to(HY1, WY) )),
             line_of(V, finger1, L1), L1 = element(_, _, _), attr_num(L1, x2, A1), attr_num(L1, y2, B1),
             line_of(V, finger2, L2), attr_num(L2, x2, A2), attr_num(L2, y2, B2),
             P1 = [X1, Y1], P2 = [X2, Y2],
             assertion(( close_to(A1, X1), close_to(B1, Y1), close_to(A2, X2), close_to(B2, Y2) )),
             % the held part: marked, labelled, its bottom centre at the tool point
             xpath_chk(V, //rect(@'data-name'=part1), R),
             assertion(xpath(R, /self(@class='part held'), _)),
             assertion(xpath(V, //text(@'data-name'=part1, text), 'part1 (held)')),
             attr_num(R, x, RX), attr_num(R, width, RW), attr_num(R, y, RY), attr_num(R, height, RH),
             PT = [TX, TY],
             assertion(close_to(RX + RW/2, TX)),
             (   V == T -> assertion(close_to(RY + RH/2, TY)) ; assertion(close_to(RY + RH, TY)) ) )),
    % the tool point is where the world has part1
    world_object(W, part1, Loc, _, _),
    assertion(maplist(close_to, Loc, Tip)).

%   Arm position unknown: no arm, and the picture says so.
test(no_links_no_arm, [nondet]) :-
    world_initial(W0), world_set_arm_unknown(W0, W),
    world_svg(W, none, Text), dom(Text, DOM),
    assertion(\+ xpath(DOM, //g(@class=arm), _)),
    texts(DOM, Ts),
    assertion(memberchk('The arm is not drawn: its position is unknown.', Ts)),
    findall(N, xpath(DOM, //rect(@class=part, @'data-name'=N), _), Ns),
    assertion(msort(Ns, [part1, part1, part2, part2, part3, part3])).

%   Names and attribute values are user data: escaped, never markup.
test(odd_names_are_escaped) :-
    Name = 'a<b>&"c\' </text><script>x</script>',
    Col = 'dark "red" & <blue>\u0001',
    world_initial(w(_, Arm, H)),
    W = w([obj(Name, [5,5,0], [-90,0,1], [1,1,1], [colour-Col])], Arm, H),
    world_svg(W, none, Text),
    dom(Text, DOM),
    assertion(\+ xpath(DOM, //script, _)),
    view(DOM, top, T, _, _),
    assertion(xpath(T, //text(@'data-name'=Name, text), Name)),
    xpath_chk(T, //rect(@'data-name'=Name), R),
    assertion(xpath(R, /self(@fill='#b0b0b0'), _)),
    xpath_chk(T, //g(@'data-name'=Name), G),
    xpath_chk(G, /self(@'data-colour'), DC),
    assertion(DC == 'dark "red" & <blue>\uFFFD').

test(a_colour_in_other_case_or_spaced_is_still_its_colour, [nondet]) :-
    world_initial(w(_, Arm, H)),
    W = w([obj(p1, [5,5,0], [-90,0,1], [1,1,1], [colour-'Light Blue']),
           obj(p2, [5,-5,0], [-90,0,1], [1,1,1], [])], Arm, H),
    world_svg(W, none, Text), dom(Text, DOM),
    view(DOM, side, Sd, _, _),
    assertion(xpath(Sd, //rect(@'data-name'=p1, @fill=lightblue), _)),
    assertion(xpath(Sd, //rect(@'data-name'=p2, @fill='#b0b0b0'), _)).

test(bad_arguments_are_type_errors) :-
    world_initial(W),
    catch(world_svg(foo, none, _), E1, true), assertion(E1 = error(type_error(world, foo), _)),
    catch(world_svg(W, links(a), _), E2, true), assertion(E2 = error(type_error(_, links(a)), _)).

%   Far parts widen the picture: nothing is cut off.
test(the_views_cover_everything_drawn) :-
    world_initial(w(_, Arm, H)),
    W = w([obj(far, [30,-20,0], [-90,0,1], [2,2,2], [])], Arm, H),
    world_svg(W, none, Text), dom(Text, DOM),
    num(DOM, 'data-scale', S),
    view(DOM, top, T, Ox, Oy),
    xpath_chk(T, //rect(@class=frame), F),
    attr_num(F, x, FX), attr_num(F, y, FY), attr_num(F, width, FW), attr_num(F, height, FH),
    part_rect(T, far, R), attr_num(R, x, RX), attr_num(R, y, RY),
    assertion(close_to(RX, Ox + 29*S)), assertion(close_to(RY, Oy + 19*S)),
    assertion(RX >= FX), assertion(RX + 2*S =< FX + FW), assertion(RY + 2*S =< FY + FH).

%   Linear in the parts: each part used to be looked up by name in every
%   view (500 and 2,000 parts: 0.48 and 5.4 s, 11 times; now 0.09 and 0.38
%   s, 4 times).  The bound allows 6 times and a busy machine.
test(the_time_is_linear_in_the_parts) :-
    temp_dir(D),
    maplist([N, T]>>( format(atom(B), "grid~w.pl", [N]), directory_file_path(D, B, F),
                      write_grid_world(F, N), capture(planner:initialize(F), _),
                      planner:current_world(W),
                      statistics(cputime, T0), world_svg(W, none, _), statistics(cputime, T1),
                      T is T1 - T0 ),
            [500, 2000], [TA, TB]),
    assertion(TB =< 6*TA + 0.1).

test(cell_svg_is_the_current_world, [nondet]) :-
    reset_planner,
    cell_svg(Text), dom(Text, DOM),
    findall(N, xpath(DOM, //g(@id=top)//rect(@'data-name'=N), _), Ns),
    assertion(Ns == [part1, part2, part3]).

:- end_tests(svg).

:- begin_tests(svg_file, [setup(reset_planner), cleanup(reset_planner)]).

test(written_whole_and_said_where, [nondet]) :-
    temp_dir(D), directory_file_path(D, 'cell.svg', F),
    write_file(F, "old content that is longer than nothing"),
    capture(planner:world(svg(F)), Out),
    format(string(Exp), "The picture of the cell is in ~w.", [F]),
    assertion(Out == [Exp]),
    read_file_to_string(F, S, [encoding(utf8)]),
    cell_svg(S1), assertion(S == S1),
    directory_files(D, Fs), assertion(msort(Fs, ['.', '..', 'cell.svg'])).

test(a_string_and_a_relative_name) :-
    temp_dir(D),
    in_temp_dir_of(D, capture(planner:world(svg("rel.svg")), Out)),
    directory_file_path(D, 'rel.svg', F),
    assertion(exists_file(F)),
    format(string(Exp), "The picture of the cell is in ~w.", [F]),
    assertion(Out == [Exp]).

test(a_symlink_is_written_through) :-
    temp_dir(D), directory_file_path(D, 'real.svg', Real), directory_file_path(D, 'link.svg', Link),
    write_file(Real, "x"),
    process_create(path(ln), ['-s', 'real.svg', 'link.svg'], [cwd(D)]),
    capture(planner:world(svg(Link)), _),
    assertion(read_link(Link, 'real.svg', _)),
    read_file_to_string(Real, S, []), assertion(sub_string(S, 0, _, _, "<?xml")).

test(a_directory_is_refused) :-
    temp_dir(D),
    capture(\+ planner:world(svg(D)), Out),
    format(string(Exp), "Task failed: cannot write the picture to ~w: it is a directory.", [D]),
    assertion(Out == [Exp]),
    assertion(exists_directory(D)),
    planner:last_failure(R), assertion(sub_atom(R, _, _, _, 'is a directory')).

test(a_fifo_is_refused) :-
    temp_dir(D), directory_file_path(D, 'pipe.svg', F),
    process_create(path(mkfifo), [F], []),
    capture(\+ planner:world(svg(F)), Out),
    format(string(Exp), "Task failed: cannot write the picture to ~w: it is not a regular file (a device, FIFO or socket).", [F]),
    assertion(Out == [Exp]),
    assertion(\+ exists_file(F)),
    directory_files(D, Fs), assertion(msort(Fs, ['.', '..', 'pipe.svg'])).

%   A device node made for the test (as root), never one of the system's.
test(a_device_node_is_refused, [condition(can_mknod)]) :-
    temp_dir(D), directory_file_path(D, 'dev.svg', F),
    process_create(path(mknod), [F, c, '1', '3'], [process(P)]), process_wait(P, exit(0)),
    capture(\+ planner:world(svg(F)), Out),
    format(string(Exp), "Task failed: cannot write the picture to ~w: it is not a regular file (a device, FIFO or socket).", [F]),
    assertion(Out == [Exp]),
    process_create(path(test), ['-c', F], [process(P2)]), process_wait(P2, St),
    assertion(St == exit(0)).

test(a_missing_directory_and_bad_names_are_refused) :-
    capture(\+ planner:world(svg('/nonexistent-rvg/cell.svg')), O1),
    assertion(O1 == ["Task failed: cannot write the picture to /nonexistent-rvg/cell.svg: there is no directory /nonexistent-rvg."]),
    capture(\+ planner:world(svg(f(x))), O2),
    assertion(O2 == ["Task failed: f(x) is not a file name: say world(svg(File))."]),
    capture(\+ planner:world(svg('')), O3),
    assertion(O3 == ["Task failed: '' is not a file name: say world(svg(File))."]),
    capture(\+ planner:world(png('x.png')), O4),
    assertion(O4 == ["Task failed: png('x.png') is not a picture of the world: say world(svg(File))."]).

test(the_help_says_it) :-
    capture(planner:help, Ls),
    assertion(( member(L, Ls), sub_string(L, _, _, _, "world(svg(File))") )).

:- end_tests(svg_file).

can_mknod :-
    catch(( tmp_file(mknod, F),
            process_create(path(mknod), [F, c, '1', '3'], [stderr(null), process(P)]),
            process_wait(P, exit(0)),
            delete_file(F) ), _, fail).

write_file(F, S) :-
    setup_call_cleanup(open(F, write, Out), write(Out, S), close(Out)).

in_temp_dir_of(D, Goal) :-
    working_directory(Old, D),
    setup_call_cleanup(true, Goal, working_directory(_, Old)).
