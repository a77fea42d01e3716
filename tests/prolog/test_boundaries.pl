/*  test_boundaries.pl -- every boundary validates (issue 13): numbers are
    finite and in range, names are names, each refusal is one line and
    changes nothing; initialize keeps the real arm while connected(yes);
    set_attr/clear_attr report as tasks.  */
:- use_module(util).
:- use_module(library(readutil)).
:- use_module('../../prolog/motion').
:- use_module('../../prolog/world').

:- dynamic b_seen/1, b_moves/1.

b_record(E) :- assertz(b_seen(E)).
b_motions(N) :-
    aggregate_all(count, ( b_seen(E), functor(E, F, _), memberchk(F, [moved, opened, gripped, rotated]) ), N).

%   Runs G (which must fail: a refusal) and checks it said one line,
%   "Task failed: ...", moved nothing, changed nothing, raised nothing.
refused(G, Line) :-
    current_world(W0),
    retractall(b_seen(_)),
    setup_call_cleanup(motion_add_listener(btest, b_record),
                       catch(capture(( G -> R = succeeded ; R = failed ), Out), E, R = raised(E)),
                       motion_remove_listener(btest)),
    assertion(R == failed),
    b_motions(N), assertion(N == 0),
    current_world(W), assertion(W == W0),
    (   Out = [Line0] -> true ; Line0 = Out ),
    assertion(sub_string(Line0, 0, _, _, "Task failed: ")),
    Line = Line0.

%   A connected arm for the tests: the actuator records every motion and
%   answers ok, as CALC does when the arm gets there.
b_actuator(From, To, _, ok) :- assertz(b_moves(From-To)).

connected_offline(G) :-
    retractall(b_moves(_)),
    setup_call_cleanup(( planner:set_setting(connected, yes), motion_set_actuator(b_actuator) ),
                       G,
                       ( motion_set_actuator(none), planner:set_setting(connected, no) )).

world_file(Text, F) :-
    temp_dir(D), directory_file_path(D, 'world.pl', F),
    open(F, write, S, [encoding(utf8)]), format(S, "~w", [Text]), close(S).

:- begin_tests(boundaries, [setup(reset_planner), cleanup(reset_planner)]).

/* Numbers: NaN, infinities and 1e308 used to escape as raw arithmetic
   errors (float_overflow, undefined) or pass into the world. */

test(non_finite_locations_are_refused_by_every_task, [setup(reset_planner)]) :-
    Nan is nan, Inf is inf, NInf is -inf,
    forall(( member(V, [Nan, Inf, NInf]),
             member(G, [fetchFromTo(part1, [V,0,0]), placeAt([0,V,0]), approach([5,5,V]),
                        moveArm([V,0,3]), stack(part1, part2, part3, [V,3,0]),
                        assemble(part1, part2, [8,V,0])]) ),
           ( refused(G, L),
             assertion(sub_string(L, _, _, _, "is not a location [X,Y,Z]: its coordinates must be finite numbers")) )).

test(huge_locations_are_out_of_range, [setup(reset_planner)]) :-
    Big is 10**400,
    forall(member(G-Exp, [ fetchFromTo(part1, [1.0e308,0,0])-"Task failed: [1.0e+308,0,0] is out of range: beyond reach.",
                           placeAt([0,1.0e308,0])-"Task failed: [0,1.0e+308,0] is out of range: beyond reach.",
                           moveArm([5,0,1.0e308])-"Task failed: [5,0,1.0e+308] is out of range: beyond reach.",
                           approach([5,0,-1.0e308])-"Task failed: [5,0,-1.0e+308] is out of range: below the table.",
                           stack(part1, part2, part3, [1.0e308,0,0])-"Task failed: [1.0e+308,0,0] is out of range: beyond reach.",
                           assemble(part1, part2, [-1.0e308,0,0])-"Task failed: [-1.0e+308,0,0] is out of range: beyond the base range (+-90 degrees).",
                           moveArm([Big,0,0])-_ ]),
           ( refused(G, L), assertion(L = Exp), assertion(sub_string(L, _, _, _, "out of range")) )).

test(rotate_gripper_takes_finite_degrees, [setup(reset_planner)]) :-
    Nan is nan, Inf is inf, Big is 10**400,
    refused(rotateGripper(Nan), L1), assertion(L1 == "Task failed: nan is not a number of degrees: it must be finite."),
    refused(rotateGripper(Inf), L2), assertion(L2 == "Task failed: inf is not a number of degrees: it must be finite."),
    refused(rotateGripper(1.0e308), L3), assertion(L3 == "Task failed: [5,0,0] is out of range: beyond the roll range (+-360 degrees)."),
    refused(rotateGripper(Big), L4), assertion(L4 == L3),
    %   and while holding a part (the turn of the part is computed first)
    capture(fetch(part1), _),
    refused(rotateGripper(Big), L5), assertion(sub_string(L5, _, _, _, "beyond the roll range")).

test(insert_checks_its_numbers, [setup(reset_planner)]) :-
    Nan is nan, Inf is inf,
    refused(insert(p4, [1.0e308,0,0], [1,1,1]), L1),
    assertion(L1 == "Task failed: p4 cannot be inserted: [1.0e+308,0,0] is outside the cell (|X| and |Y| at most 100 in, Z at most 100 in)."),
    refused(insert(p4, [Nan,0,0], [1,1,1]), L2),
    assertion(L2 == "Task failed: p4 cannot be inserted: [nan,0,0] is not a location: its coordinates must be finite numbers."),
    refused(insert(p4, [3,-3,-1], [1,1,1]), L3),
    assertion(L3 == "Task failed: p4 cannot be inserted: [3,-3,-1] is below the table."),
    refused(insert(p4, [3,-3,0], [1,Inf,1]), L4),
    assertion(L4 == "Task failed: [1,inf,1] are not features: dimensions must be finite numbers."),
    refused(insert(p4, [3,-3,0], [1,1.0e308,1]), L5),
    assertion(L5 == "Task failed: [1,1.0e+308,1] are not features: dimensions are 0.01 to 100 in."),
    refused(insert(p4, [3,-3,0], [1,Nan,1]), L6),
    assertion(L6 == "Task failed: [1,nan,1] are not features [L,W,H] (positive numbers)."),
    refused(insert(p4, [3,-3,0], [1,0.001,1]), L7),
    assertion(L7 == "Task failed: [1,0.001,1] are not features: dimensions are 0.01 to 100 in.").

/* Names */

%   A part named nothing made fetch(nothing) succeed without moving; an
%   empty name was accepted ("Task failed:  would overlap nothing").
test(keywords_and_bad_names_cannot_name_a_part, [setup(reset_planner)]) :-
    refused(insert(nothing, [3,-3,0], [1,1,1]), L1),
    assertion(L1 == "Task failed: nothing is a keyword of the planner (what an empty gripper holds), not a name for a part."),
    refused(insert(none, [3,-3,0], [1,1,1]), L2),
    assertion(L2 == "Task failed: none is a keyword of the planner (no part at all), not a name for a part."),
    refused(insert('', [3,-3,0], [1,1,1]), L3),
    assertion(L3 == "Task failed: the empty name cannot name a part."),
    refused(insert('a\nb', [3,-3,0], [1,1,1]), L4),
    assertion(L4 == "Task failed: 'a\\nb' cannot name a part: a name has no control characters (newlines, tabs)."),
    refused(insert(' part9', [3,-3,0], [1,1,1]), L5),
    assertion(L5 == "Task failed: ' part9' cannot name a part: a name does not begin or end with a space."),
    refused(insert(f(x), [3,-3,0], [1,1,1]), L6),
    assertion(L6 == "Task failed: f(x) is not an object name."),
    refused(fetch(nothing), L7),
    assertion(L7 == "Task failed: nothing is a keyword of the planner (what an empty gripper holds), not a name for a part.").

test(fetch_nothing_never_succeeds, [setup(reset_planner)]) :-
    refused(fetch(nothing), _),
    refused(putOn(nothing, part3), _),
    refused(fetchFromTo(nothing, [9,0,0]), _).

%   A name with spaces works everywhere: tasks, the report, the listing,
%   Left undone (quoted, as one types it), attributes.
test(a_name_with_spaces_works_everywhere, [setup(reset_planner), nondet]) :-
    autoAnswer(yes),
    capture(insert('My Part', [3,-3,0], [1,1,1]), O1),
    assertion(O1 == ["My Part inserted at [3,-3,0]."]),
    capture(( fetchFromTo('My Part', [9,2,0]), putOn(part1, 'My Part'), world ), O2),
    assertion(memberchk("SUB TASK: FETCH FROM TO. Fetching My Part and placing at [9,2,0].", O2)),
    assertion(memberchk("My Part is located at: [9,2,0], oriented: [-90,0,1],", O2)),
    current_world(W), assertion(world_rests_on(W, part1, 'My Part')),
    capture(\+ remove('My Part'), O3),
    assertion(O3 == ["Task failed: My Part has part1 on top of it."]),
    set_attr('My Part', colour, 'dark red'),
    attr('My Part', colour, C), assertion(C == 'dark red'),
    autoAnswer(no),
    capture(\+ stack(part2, 'My Part', part3, [6,-3,0]), O4),
    last(O4, Undone),
    assertion(Undone == "Left undone: putOn('My Part', part3), putOn(part2, 'My Part').").

/* Attributes */

%   set_attr(ghost, colour, red) printed "Unknown message: planner_failure(...)".
test(set_attr_on_an_unknown_part_says_so_once, [setup(reset_planner)]) :-
    refused(set_attr(ghost, colour, red), L1),
    assertion(L1 == "Task failed: there is no object ghost in the world."),
    last_failure(R), assertion(R == 'there is no object ghost in the world'),
    refused(clear_attr(ghost, colour), L2),
    assertion(L2 == "Task failed: there is no object ghost in the world.").

test(attribute_values_are_atoms_or_finite_numbers, [setup(reset_planner)]) :-
    set_attr(part1, colour, 'dark red'), attr(part1, colour, C1), assertion(C1 == 'dark red'),
    set_attr(part1, colour, "light blue"), attr(part1, colour, C2), assertion(C2 == 'light blue'),
    set_attr(part1, weight, 2.5), attr(part1, weight, Wt), assertion(Wt == 2.5),
    Nan is nan,
    refused(set_attr(part1, weight, Nan), L1), assertion(L1 == "Task failed: nan is not a finite number."),
    refused(set_attr(part1, colour, f(_)), L2),
    assertion(L2 == "Task failed: f(A) is not an attribute value (an atom such as red or 'dark red', or a number)."),
    refused(set_attr(part1, 'K'(x), red), L3),
    assertion(L3 == "Task failed: 'K'(x) is not an attribute name.").

/* initialize while connected(yes) */

%   The arm was taken from the file: the next depart was skipped and the
%   first @STEP ran diagonally from table level.  Now the real pose stays.
test(initialize_while_connected_keeps_the_real_arm, [setup(reset_planner)]) :-
    repo_path('tests/worlds/appendix_f.pl', F),
    connected_offline((
        capture(moveArm([6,0,1]), _),
        capture(initialize(F), Out),
        arm(L, O),
        retractall(b_moves(_)),
        capture(fetch(part2), _),
        findall(M, b_moves(M), [First|_]) )),
    assertion(L-O == [6,0,1]-[-90,0,0]),
    format(string(Note), "The arm is connected and stays where it is, at [6,0,1]; the file's arm/2 (line 5) was ignored.", []),
    assertion(memberchk(Note, Out)),
    assertion(memberchk("The arm is located at: [6, 0, 1], Pitch=-90, Roll=0, Grip=0.", Out)),
    %   the first motion departs straight up from where the arm really is
    assertion(First = p(6,0,1,_,_,_)-p(6,0,5,_,_,_)).

test(initialize_0_while_connected_keeps_the_real_arm, [setup(reset_planner)]) :-
    connected_offline(( capture(moveArm([6,1,2]), _), capture(initialize, Out), arm(L, _) )),
    assertion(L == [6,1,2]),
    assertion(memberchk("The arm is connected and stays where it is, at [6,1,2].", Out)).

%   initialize after a fetch reset "holding", and the next fetch opened
%   the gripper over the real part.  While connected it is refused unless
%   the file itself says the part is in the gripper.
test(initialize_while_holding_is_refused_when_connected, [setup(reset_planner)]) :-
    repo_path('tests/worlds/appendix_f.pl', F),
    connected_offline(( capture(fetch(part1), _),
                        refused(initialize(F), L1),
                        refused(initialize, L2),
                        holding(H) )),
    assertion(H == part1),
    format(string(E1), "Task failed: the world file ~w was refused: the gripper holds part1 and the arm is connected, but the file says holding(nothing): put part1 down first, or give the file a holding/1 with the part at the arm's point; the world is unchanged.", [F]),
    assertion(L1 == E1),
    assertion(L2 == "Task failed: the gripper holds part1 and the arm is connected: put it down (unGrip or placeAt) before initialize.").

test(initialize_while_holding_with_a_file_that_agrees, [setup(reset_planner)]) :-
    world_file("loc(block, [5,5,0], [-90,0,1]). feat(block, [1,1,1]).\nloc(cube, [9,0,0], [-90,0,1]). feat(cube, [1,1,1]).\nholding(block).\n", F),
    connected_offline(( capture(fetch(part1), _),
                        capture(initialize(F), _),
                        holding(H), arm(L, _),
                        retractall(b_moves(_)),
                        capture(fetch(cube), Out) )),
    assertion(H-L == block-[5,5,0]),
    %   the held part is stored first, never dropped by an opening gripper
    assertion(memberchk("---->Storing object in gripper at [2,-5,0]<----", Out)).

test(initialize_connected_empty_gripper_refuses_a_file_that_holds, [setup(reset_planner)]) :-
    world_file("loc(block, [6,0,1], [-90,0,1]). feat(block, [1,1,1]).\nloc(base, [6,0,0], [-90,0,1]). feat(base, [1,1,1]).\nholding(block).\n", F),
    connected_offline(( capture(moveArm([6,0,1]), _), refused(initialize(F), L) )),
    format(string(E), "Task failed: the world file ~w was refused: the file says holding(block), but the connected gripper holds nothing; the world is unchanged.", [F]),
    assertion(L == E).

%   Offline the file describes the whole cell, arm included (unchanged).
test(initialize_offline_takes_the_files_arm, [setup(reset_planner)]) :-
    repo_path('tests/worlds/appendix_f.pl', F),
    capture(( moveArm([6,0,1]), initialize(F) ), Out),
    arm(L, _), assertion(L == [3,3,5]),
    assertion(\+ ( member(S, Out), sub_string(S, _, _, _, "connected") )).

:- end_tests(boundaries).
