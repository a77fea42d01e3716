/*  assemble_checks.pl -- the planner's connected(yes) on tmsim, for
    test_assemble.sh: Appendix A's assemble, and the same task with the
    STOP key pressed or the line closed in the middle (tmsim injects
    them, --fault-file).  Phases are goals named on the command line; each
    prints "ok - ..." / "not ok - ...".  The argument after --: the port.
*/
:- use_module('../../prolog/planner').

check(Name, Goal) :-
    (   catch(Goal, E, (print_message(error, E), fail))
    ->  format("ok - ~w~n", [Name])
    ;   format("not ok - ~w~n", [Name])
    ),
    flush_output.

port(P) :- current_prolog_flag(argv, [P|_]).

near_counts(Point) :-                   % Point is where the registers are
    robot:robot_counts(C), robot:robot_ik(Point, K),
    maplist([A,B]>>(abs(A-B) =< 1), C, K).

at_counts(Point) :-                     % exactly
    robot:robot_counts(C), robot:robot_ik(Point, C).

full :-
    port(Port),
    check('connected(yes) on tmsim', ( robotPort(Port), connected(yes) )),
    check('assemble(part1, part2, [8.0,0.0,0.0]) completes',
          assemble(part1, part2, [8.0,0.0,0.0])),
    check('the planner\'s arm ends at [8,0,5] pitch -90 roll 90 grip 3',
          ( planner:arm_point(p(X,Y,Z,P,R,G)),
            maplist([A,B]>>(abs(A-B) < 1.0e-6), [X,Y,Z,P,R,G], [8,0,5,-90,90,3]) )),
    check('tmsim\'s registers = the kinematics of that point', at_counts(p(8,0,5,-90,90,3))).

%   Range checking before anything is sent, and no arm at all.
reject :-
    port(Port),
    robotPort(Port), connected(yes),
    check('reject: a point beyond reach fails the task', \+ moveArm([30,0,0])),
    check('reject: the arm has not moved',
          ( planner:arm_point(p(X,Y,Z,P,R,G)),
            maplist([A,B]>>(A =:= B), [X,Y,Z,P,R,G], [5,0,0,-90,0,0]) )),
    robotPort('/nonexistent/teachmover'),
    check('no arm: connected(yes) fails', \+ connected(yes)).

stop :-
    port(Port),
    robotPort(Port), connected(yes),
    check('STOP: the task fails', \+ assemble(part1, part2, [8.0,0.0,0.0])),
    check('STOP: the world model\'s arm matches tmsim\'s registers',
          ( planner:arm_point(A), near_counts(A) )),
    check('STOP: a following connected(yes) succeeds', connected(yes)),
    check('STOP: and the arm moves on safely', moveArm([5,0,5])),
    check('STOP: to exactly the planned point',
          ( planner:arm_point(A2), at_counts(A2) )).

lost :-
    port(Port),
    robotPort(Port), connected(yes),
    check('hangup: the task fails', \+ assemble(part1, part2, [8.0,0.0,0.0])),
    check('hangup: the arm\'s position is unknown', \+ catch(planner:arm_point(_), _, fail)),
    check('hangup: no motion until connected(yes)', \+ moveArm([5,0,5])),
    check('hangup: connected(yes) to the line again', connected(yes)),
    check('hangup: the world model\'s arm matches tmsim\'s registers',
          ( planner:arm_point(A0), near_counts(A0) )),
    check('hangup: the arm moves again', moveArm([5,0,5])),
    check('hangup: to exactly the planned point', ( planner:arm_point(A), at_counts(A) )).
