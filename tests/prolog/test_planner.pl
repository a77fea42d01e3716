/*  test_planner.pl -- the planner's behaviour beyond the appendices:
    refusals before the first motion, failures midway, faults on the
    actuator, the listener interface, safePlacement, the user commands.  */
:- use_module(util).
:- use_module(library(readutil)).
:- use_module(library(process)).
:- use_module('../../prolog/motion').
:- use_module('../../prolog/world').

:- dynamic seen/1, script/1.

record(E) :- assertz(seen(E)).

motions(N) :-
    aggregate_all(count, ( seen(E), functor(E, F, _), memberchk(F, [moved, opened, gripped, rotated]) ), N).

with_recorder(G) :-
    retractall(seen(_)),
    setup_call_cleanup(motion_add_listener(test, record), G, motion_remove_listener(test)).

%   An actuator that plays a script: ok for N motions, then the outcome.
scripted(From, To, _Speed, Outcome) :-
    retract(script(S)),
    (   S = after(0, Final)
    ->  outcome_for(Final, From, To, Outcome), assertz(script(done))
    ;   S = after(N, Final)
    ->  Outcome = ok, N1 is N - 1, assertz(script(after(N1, Final)))
    ;   Outcome = ok, assertz(script(S))
    ).

outcome_for(stop, p(X0,Y0,Z0,P,R,G0), p(X,Y,Z,_,_,G), stopped(p(XM,YM,ZM,P,R,GM))) :-
    XM is (X0+X)/2, YM is (Y0+Y)/2, ZM is (Z0+Z)/2, GM is (G0+G)/2.
outcome_for(lose, _, _, lost('timeout waiting for the reply')).
outcome_for(reject, _, _, rejected('beyond reach')).

with_actuator(Script, G) :-
    retractall(script(_)), assertz(script(Script)),
    setup_call_cleanup(motion_set_actuator(scripted), G, motion_set_actuator(none)).

:- begin_tests(planner, [setup(reset_planner), cleanup(reset_planner)]).

test(unknown_object_moves_nothing, [setup(reset_planner)]) :-
    current_world(W0),
    with_recorder(capture(\+ fetchFromTo(part9, [8,0,0]), Out)),
    motions(0), current_world(W), W == W0,
    assertion(memberchk("Task failed: there is no object part9 in the world.", Out)),
    last_failure(R), R == 'there is no object part9 in the world'.

test(out_of_reach_moves_nothing, [setup(reset_planner)]) :-
    current_world(W0),
    with_recorder(capture(\+ fetchFromTo(part1, [20,0,0]), Out)),
    motions(0), current_world(W), W == W0,
    assertion(Out == ["Task failed: [20,0,0] is out of range: beyond reach."]).

test(too_close_to_the_body, [setup(reset_planner)]) :-
    capture(\+ fetchFromTo(part1, [1,0,0]), Out),
    assertion(Out == ["Task failed: [1,0,0] is out of range: too close to the body."]).

test(stack_of_equal_parts, [setup(reset_planner)]) :-
    with_recorder(capture(\+ stack(part1, part1, part3, [3,3,0]), Out)),
    motions(0),
    assertion(Out == ["Task failed: part1 and part1 and part3 are not unique! Aborting."]).

test(bad_location_argument, [setup(reset_planner)]) :-
    capture(\+ assemble(part1, part2, [8,0]), Out),
    assertion(Out == ["Task failed: [8,0] is not a location [X,Y,Z]."]).

test(stack_too_tall_for_the_arm, [setup(reset_planner)]) :-
    capture(( insert(tall, [9,-6,0], [1,1,9]) ), _),
    with_recorder(capture(\+ stack(part1, tall, part3, [12,0,0]), Out)),
    motions(0),
    %   "beyond reach" from the planner's own check, or the wrist's pitch
    %   limit from CALC's kinematics when calc.so is built.
    Out = [Line],
    assertion(sub_string(Line, 0, _, _, "Task failed: [12,0,")),
    assertion(sub_string(Line, _, _, _, "is out of range")).

test(answer_no_moves_nothing, [setup(reset_planner)]) :-
    repo_path('tests/worlds/appendix_f.pl', F), capture(initialize(F), _),
    current_world(W0), autoAnswer(no),
    with_recorder(capture(\+ stack(part1, part2, part3, [3,3,0]), Out)),
    motions(0), current_world(W), W == W0,
    assertion(append(_, ["  Want to clear the top of part3 (y or n)? n",
                         "Task failed: part3 has part2 on top of it and its top was not cleared.",
                         "Left undone: fetchFromTo(part3, [3,3,0]), putOn(part2, part3), putOn(part1, part2)."], Out)).

%   Answer y, then n: the task stops midway; the world holds exactly the
%   moves made, which MOVES.MIC (complete, ending where the arm is) shows.
test(failure_midway_keeps_the_world_true) :-
    repo_path('tests/worlds/appendix_f.pl', F),
    tmp_file(mic, Mic),
    format(string(G), "initialize('~w'), saveMoves('~w'), (stack(part1, part2, part3, [3,3,0]) -> true ; true), world", [F, Mic]),
    run_planner(G, "y\nn\n", Out),
    assertion(append(_, ["Task failed: part2 has part1 on top of it and its top was not cleared.",
                         "Left undone: putOn(part2, part3), putOn(part1, part2).",
                         "part1 is located at: [2,5,1.5], oriented: [-90,0,1],",
                         "  features: [1,1,1].",
                         "part2 is located at: [2,5,0], oriented: [-90,0,1.5],",
                         "  features: [1.5,1.5,1.5].",
                         "part3 is located at: [3,3,0], oriented: [-90,0,2],",
                         "  features: [4,2,1].",
                         "The arm is located at: [3, 3, 5], Pitch=-90, Roll=0, Grip=3.",
                         "The gripper is holding: nothing."], Out)),
    read_file_to_string(Mic, Text, []),
    split_string(Text, "\n", "", Ls), include([L]>>sub_string(L, 0, _, _, "move"), Ls, Ms), last(Ms, LastLine),
    assertion(LastLine == "move ( 3.00, 3.00, 5.00, -90.00, 0.00, 3.00 )"),
    %   and micc compiles it: the file is a whole program.
    repo_path('micc/micc', Micc),
    temp_dir(LD), directory_file_path(LD, 'M.LST', Lst), directory_file_path(LD, 'M.OPC', Opc),
    process_create(Micc, ['-l', Lst, '-o', Opc, Mic], [stdout(null), stderr(null), process(P)]),
    process_wait(P, Status),
    assertion(Status == exit(0)),
    assertion(exists_file(Opc)).

test(listener_sees_every_motion_of_appendix_e, [setup(reset_planner)]) :-
    with_recorder(capture(assemble(part1, part2, [8.0,0.0,0.0]), _)),
    motions(N), assertion(N == 41).

test(stop_key_leaves_the_world_where_the_arm_stopped, [setup(reset_planner)]) :-
    with_actuator(after(3, stop),
                  capture(\+ assemble(part1, part2, [8,0,0]), Out)),
    %   motions: depart [5,0,5], above [5,5,5], open; the 4th (down to
    %   [5,5,0]) is stopped halfway, at [5,5,2.5] with the gripper open.
    arm(L, O), assertion(maplist(=:=, L, [5,5,2.5])), assertion(maplist(=:=, O, [-90,0,3])),
    holding(nothing), loc(part1, [5,5,0], _),
    assertion(memberchk("Task failed: the arm stopped at [5,5,2.5] before reaching [5,5,0] (STOP key).", Out)),
    capture(fetchFromTo(part2, [8,0,3]), _),
    loc(part2, P2, _), assertion(P2 == [8,0,1]).

test(stop_while_carrying_moves_the_part_with_the_arm, [setup(reset_planner)]) :-
    with_actuator(after(6, stop), capture(\+ fetchFromTo(part1, [8,0,3]), _)),
    holding(part1), arm(L, _), loc(part1, L2, _), assertion(L == L2).

test(lost_contact_refuses_further_motion, [setup(reset_planner)]) :-
    with_actuator(after(2, lose), capture(\+ fetchFromTo(part1, [9,2,0]), Out1)),
    \+ arm(_, _),
    assertion(memberchk("Task failed: lost contact with the arm (timeout waiting for the reply); its position is unknown until connected(yes).", Out1)),
    with_recorder(capture(\+ moveArm([5,0,5]), Out2)),
    motions(0),
    assertion(Out2 == ["Task failed: the arm's position is unknown after a fault on the serial line; re-synchronise with connected(yes)."]).

test(calc_rejection_moves_nothing, [setup(reset_planner)]) :-
    current_world(W0),
    with_actuator(after(0, reject), capture(\+ moveArm([6,0,2]), Out)),
    current_world(W), W == W0,
    assertion(Out == ["Task failed: CALC refused to move to [6,0,2]: beyond reach."]).

test(safe_placement_finds_a_free_nearby_spot, [setup(reset_planner), nondet]) :-
    repo_path('tests/worlds/appendix_f.pl', F), capture(initialize(F), _),
    autoAnswer(yes), safePlacement(yes),
    capture(stack(part1, part2, part3, [3,3,0]), Out),
    assertion(memberchk("Stack Operation: Completed.", Out)),
    \+ memberchk("SUB TASK: FETCH FROM TO. Fetching part1 and placing at [3.75,4.25,0].", Out),
    current_world(W),
    forall(( world_object_box(W, A, BA), world_object_box(W, B, BB), A @< B ),
           \+ boxes_overlap(BA, BB)),
    world_rests_on(W, part1, part2), world_rests_on(W, part2, part3),
    loc(part3, [3,3,0], _).

test(default_placement_keeps_the_thesis_nearby_spot, [setup(reset_planner)]) :-
    %   The spot overlaps part3 by 0.25 in; part1 comes to rest on part3's
    %   edge there (test_safety.pl checks every motion of this task).
    repo_path('tests/worlds/appendix_f.pl', F), capture(initialize(F), _),
    autoAnswer(yes),
    capture(stack(part1, part2, part3, [3,3,0]), Out),
    assertion(memberchk("SUB TASK: FETCH FROM TO. Fetching part1 and placing at [3.75,4.25,0].", Out)),
    assertion(\+ ( member(S, Out), sub_string(S, _, _, _, "is not free") )).

test(depart_returns_the_distance, [setup(reset_planner)]) :-
    capture(depart(D), _), assertion(D =:= 5),
    capture(depart(D2), _), assertion(D2 =:= 0).

test(moveArm_and_rotate, [setup(reset_planner)]) :-
    capture(( moveArm([6,1,4]), rotateGripper(-45) ), _),
    arm(L, O), L == [6,1,4], O == [-90,-45,0].

test(grip_and_unGrip_by_hand, [setup(reset_planner)]) :-
    capture(( moveArm([5,5,5]), unGrip, moveArm([5,5,0]), grip ), Out),
    holding(part1),
    assertion(Out == ["Released Object: nothing", "Gripping Object: part1"]),
    capture(( moveArm([6,6,3]), unGrip ), _),
    holding(nothing), loc(part1, L, _), assertion(L == [6,6,0]).

test(putOn_asks_to_clear_the_destination, [setup(reset_planner), nondet]) :-
    autoAnswer(yes),
    capture(( putOn(part1, part3), putOn(part2, part3) ), Out),
    current_world(W),
    world_rests_on(W, part2, part3), \+ world_rests_on(W, part1, part3),
    assertion(memberchk("  Want to clear the top of part3 (y or n)? y", Out)).

test(mate_and_fasten_by_hand, [setup(reset_planner)]) :-
    capture(( putOn(part2, part3), mate(part3, part2), fasten(part2, part3) ), _),
    \+ loc(part2, _, _), feat(part3, F), assertion(F == [4, 2, 2.5]).

test(fasten_needs_the_parts_stacked, [setup(reset_planner)]) :-
    capture(\+ fasten(part1, part2), Out),
    assertion(memberchk("Task failed: part1 is not on top of part2, so it cannot be fastened to it.", Out)).

test(insert_and_remove, [setup(reset_planner)]) :-
    capture(insert(part4, [3,-3,0], [1,1,0.5]), O1),
    assertion(O1 == ["part4 inserted at [3,-3,0]."]),
    loc(part4, [3,-3,0], [-90,0,1]),
    capture(\+ insert(part5, [5,5,0], [1,1,1]), O2),
    assertion(O2 == ["Task failed: part5 would overlap part1."]),
    capture(\+ insert(part5, [3,-3,4], [1,1,1]), O3),
    assertion(O3 == ["Task failed: part5 would float at [3,-3,4]: nothing is under it."]),
    capture(remove(part4), _), \+ loc(part4, _, _).

test(remove_refuses_a_support, [setup(reset_planner)]) :-
    capture(putOn(part1, part2), _),
    capture(\+ remove(part2), Out),
    assertion(Out == ["Task failed: part2 has part1 on top of it."]).

test(attributes_live_in_the_world, [setup(reset_planner)]) :-
    attr(part1, colour, red), attr(part3, shape, block),
    set_attr(part1, colour, yellow), attr(part1, colour, yellow),
    \+ attr(part1, colour, red),
    capture(fetchFromTo(part1, [9,3,0]), _),
    attr(part1, colour, yellow).

test(help_is_table_3_1, [setup(reset_planner)]) :-
    capture(help, [First|_]),
    assertion(First == "*= Robot Planning Commands from Highest To Lowest Abstraction Level =*").

test(speed_range, [setup(reset_planner)]) :-
    speed(15), capture(\+ speed(16), Out),
    assertion(Out == ["Task failed: speed must be an integer 0..15, not 16."]).

test(save_moves_to_a_named_file, [setup(reset_planner), nondet]) :-
    tmp_file(moves, F),
    capture(( saveMoves(F), moveArm([6,0,3]), saveMoves(no) ), Out),
    assertion(Out = ["Command output *ENABLED*.", _, _, "Command output *DISABLED*."]),
    read_file_to_string(F, S, []),
    sub_string(S, _, _, _, "move ( 6.00, 0.00, 3.00, -90.00, 0.00, 0.00 )").

test(reopening_appends, [setup(reset_planner)]) :-
    tmp_file(moves, F),
    capture(( saveMoves(F), saveMoves(no), moveArm([6,0,3]), saveMoves(F) ), _),
    miclog:miclog_reset,
    capture(saveMoves(F), _),
    read_file_to_string(F, S, []),
    aggregate_all(count, sub_string(S, _, _, _, "(* File Re-Opened For Output *)"), 3),
    aggregate_all(count, sub_string(S, _, _, _, "=START="), 1).

test(end_of_input_answers_no) :-
    repo_path('tests/worlds/appendix_f.pl', F),
    format(string(G), "initialize('~w'), (stack(part1, part2, part3, [3,3,0]) -> true ; true)", [F]),
    run_planner(G, "", Out),
    assertion(append(_, ["  Want to clear the top of part3 (y or n)? n",
                         "Task failed: part3 has part2 on top of it and its top was not cleared.",
                         "Left undone: fetchFromTo(part3, [3,3,0]), putOn(part2, part3), putOn(part1, part2)."], Out)).

test(unclear_answers_are_asked_again) :-
    repo_path('tests/worlds/appendix_f.pl', F),
    format(string(G), "initialize('~w'), (fetchFromTo(part3, [8,0,0]) -> true ; true), world", [F]),
    run_planner(G, "maybe\nyes\n", Out),
    assertion(append(_, ["  Want to clear the top of part3 (y or n)? maybe",
                         "Please answer y or n.",
                         "  Want to clear the top of part3 (y or n)? yes"|_], Out)),
    assertion(memberchk("part3 is located at: [8,0,0], oriented: [-90,0,2],", Out)).

test(a_part_out_of_reach_is_refused_before_moving, [setup(reset_planner)]) :-
    capture(insert(far, [14,0,0], [1,1,1]), _),
    with_recorder(capture(\+ assemble(far, part2, [8,0,0]), Out)),
    motions(0),
    Out = [Line],
    assertion(sub_string(Line, 0, _, _, "Task failed: far cannot be fetched where it is: [14,0,")).

:- end_tests(planner).
