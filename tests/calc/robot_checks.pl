/*  robot_checks.pl -- checks of prolog/robot.pl against tmsim, for
    test_robot.sh.  Each phase is one goal named on the command line; it
    prints "ok - ..." or "not ok - ..." per check, and the shell counts
    them.  The shell starts tmsim with --fault-file and passes the port and
    that file as the arguments after --; a phase injects a fault into its
    next move by writing the file ("ID KIND [ARG]", tmsim.c).
*/
:- use_module('../../prolog/robot').

check(Name, Goal) :-
    (   catch(Goal, E, (print_message(error, E), fail))
    ->  format("ok - ~w~n", [Name])
    ;   format("not ok - ~w~n", [Name])
    ).

port(P) :- current_prolog_flag(argv, [P|_]).

%   Arm fault Spec for the next motion command.
inject(Id, Spec) :-
    current_prolog_flag(argv, [_, F|_]),
    setup_call_cleanup(open(F, write, S), format(S, "~w ~w~n", [Id, Spec]), close(S)).

near_counts(Point) :-                   % Point is where the registers are
    robot:robot_counts(C), robot:robot_ik(Point, K),
    maplist([A,B]>>(abs(A-B) =< 1), C, K).

offline :-
    check('robot_available: calc.so loads', robot_available),
    check('robot_check: reachable point is ok', robot_check(p(5,0,5,-90,0,0), ok)),
    check('robot_check: beyond reach names the limit',
          robot_check(p(30,0,0,-90,0,0), rejected('beyond reach'))),
    check('robot_check: integers and floats alike', robot_check(p(8.0,0,1,-90,90.0,1.5), ok)),
    check('robot_check: a non-point is a type error',
          catch(robot_check(foo, _), error(type_error(_, foo), _), true)),
    check('not connected before robot_connect', \+ robot_connected),
    check('robot_connect to a missing port throws robot(Msg)',
          catch(robot_connect('/nonexistent/tty'), error(robot(M), _), atom(M))),
    check('robot_read without a port throws robot(Msg)',
          catch(robot_read(_), error(robot(_), _), true)).

moves :-
    port(Port),
    check('robot_connect', robot_connect(Port)),
    check('robot_connected', robot_connected),
    check('robot_read at home', robot_read(p(5.0,0.0,0.0,-90.0,0.0,0.0))),
    check('robot_move ok', robot_move(p(5,0,0,-90,0,0), p(5,0,5,-90,0,0), 15, ok)),
    check('registers = IK of the target',
          ( robot:robot_counts(C), robot:robot_ik(p(5,0,5,-90,0,0), C) )),
    check('robot_read after the move', robot_read(p(5.0,0.0,5.0,-90.0,0.0,0.0))),
    check('robot_move rejected, reason named',
          robot_move(p(5,0,5,-90,0,0), p(30,0,0,-90,0,0), 15, rejected('beyond reach'))),
    check('gripping is a move of the grip coordinate',
          ( robot_move(p(5,0,5,-90,0,0), p(5,0,5,-90,0,3), 15, ok),
            robot_move(p(5,0,5,-90,0,3), p(5,0,5,-90,0,1.5), 15, ok),
            robot_read(p(_,_,_,_,_,G)), G =:= 1.5 )),
    check('speed outside 0..15 is a type error',
          catch(robot_move(p(5,0,5,-90,0,0), p(5,0,5,-90,0,0), 16, _),
                error(type_error(_, 16), _), true)),
    check('a bad From is a type error',
          catch(robot_move(here, p(5,0,5,-90,0,0), 15, _), error(type_error(_, here), _), true)),
    check('robot_grip_agrees: the read-back grip agrees with 1.5 in',
          ( robot_read(p(_,_,_,_,_,G2)), robot_grip_agrees(G2, 1.5) )),
    check('robot_grip_agrees: and not with a 1 in part', \+ robot_grip_agrees(1.5, 1.0)),
    check('robot_grip_agrees: within 0.01 in', robot_grip_agrees(1.0027, 1)),
    robot_move(p(5,0,5,-90,0,1.5), p(5,0,0,-90,0,0), 15, _).

%   Faults injected by tmsim into the next move: the STOP key half way,
%   a joint limit half way, a controller restart.
stop :-
    port(Port),
    robot_connect(Port),
    inject(1, stop),
    robot_move(p(5,0,0,-90,0,0), p(5,0,5,-90,0,0), 4, O),
    check('STOP: robot_move answers stopped(Actual, fault(stop_key, part, Text))',
          O = stopped(_, fault(stop_key, part, _))),
    (   O = stopped(A, fault(_, _, T))
    ->  check('STOP: Actual is where tmsim stopped', near_counts(A)),
        check('STOP: robot_read agrees', ( robot_read(R), near_counts(R) )),
        check('STOP: the text names the STOP key', sub_atom(T, 0, _, _, 'STOP key')),
        A = p(_,_,Z,_,_,_),
        check('STOP: a partial move (0 < z < 5)', (Z > 0, Z < 5))
    ;   true
    ),
    check('STOP: the next move goes on', robot_move(p(5,0,1,-90,0,0), p(5,0,5,-90,0,0), 15, ok)),
    check('STOP: and ends on the IK counts',
          ( robot:robot_counts(C), robot:robot_ik(p(5,0,5,-90,0,0), C) )),
    inject(2, limit),
    robot_move(p(5,0,5,-90,0,0), p(5,5,5,-90,0,0), 15, O2),
    check('limit: stopped(_, fault(joint_limit, part, \'joint limit (the controller cut the move short)\'))',
          O2 = stopped(_, fault(joint_limit, part, 'joint limit (the controller cut the move short)'))),
    check('limit: not the STOP key', \+ O2 = stopped(_, fault(stop_key, _, _))),
    inject(3, 'limit 0'),
    robot_move(p(5,0,5,-90,0,0), p(5,5,5,-90,0,0), 15, O3),
    check('limit at once: the arm did not move (Moved = none)',
          O3 = stopped(_, fault(joint_limit, none, 'joint limit (the controller refused the move)'))),
    %   A gripper set to a 1 in part, then the controller restarts: the
    %   registers, and so the read-back grip, go to zero.
    check('grip 1 in', robot_move(p(5,2.5,5,-90,0,0), p(5,2.5,5,-90,0,1), 15, ok)),
    check('the read-back grip agrees with a 1 in part',
          ( robot_read(p(_,_,_,_,_,G1)), robot_grip_agrees(G1, 1) )),
    inject(4, restart),
    robot_move(p(5,2.5,5,-90,0,1), p(8,0,5,-90,0,1), 15, O4),
    check('restart: lost(fault(restart, unknown, _)): the registers were reset',
          O4 = lost(fault(restart, unknown, _))),
    check('restart: motion is refused until robot_connect',
          robot_move(p(5,0,0,-90,0,0), p(5,0,1,-90,0,0), 15, lost(fault(restart, _, _)))),
    check('restart: the registers read back are zero, the point home',
          ( robot_read(H), H = p(5.0,0.0,0.0,-90.0,0.0,0.0), robot:robot_counts([0,0,0,0,0,0]) )),
    check('restart: the read-back grip no longer agrees with the 1 in part',
          ( robot_read(p(_,_,_,_,_,G0)), G0 =:= 0, \+ robot_grip_agrees(G0, 1) )),
    check('restart: robot_connect, and it moves again',
          ( robot_connect(Port), robot_move(p(5,0,0,-90,0,0), p(5,0,1,-90,0,0), 15, ok) )).

%   tmsim closes the line as the move arrives (and opens a new pty on the
%   same link, as a cable pulled and put back).
lost :-
    port(Port),
    robot_connect(Port),
    inject(5, hangup),
    robot_move(p(5,0,0,-90,0,0), p(5,0,5,-90,0,0), 4, O),
    check('hangup: robot_move answers lost(fault(hangup, unknown, Text))',
          O = lost(fault(hangup, unknown, _))),
    check('hangup: motion is refused until robot_connect, naming the fault',
          ( robot_move(p(5,0,0,-90,0,0), p(5,0,0,-90,0,0), 15, lost(fault(hangup, _, T))),
            sub_atom(T, _, _, _, reconnect), sub_atom(T, _, _, _, 'line closed') )),
    check('hangup: a rejected point is still rejected',
          robot_move(p(5,0,0,-90,0,0), p(30,0,0,-90,0,0), 15, rejected(_))),
    check('hangup: robot_connect to the line again', robot_connect(Port)),
    check('hangup: moves again', robot_move(p(5,0,0,-90,0,0), p(5,0,5,-90,0,0), 15, ok)),
    robot_disconnect,
    check('robot_disconnect', \+ robot_connected),
    check('not connected: lost(fault(not_connected, unknown, _))',
          robot_move(p(5,0,5,-90,0,0), p(5,0,4,-90,0,0), 15, lost(fault(not_connected, unknown, _)))).

wait_for(F, N) :-
    (   exists_file(F) -> true
    ;   N > 0 -> sleep(0.1), N1 is N - 1, wait_for(F, N1)
    ;   true
    ).
