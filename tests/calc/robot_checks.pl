/*  robot_checks.pl -- checks of prolog/robot.pl against tmsim, for
    test_robot.sh.  Each phase is one goal named on the command line; it
    prints "ok - ..." or "not ok - ..." per check, and the shell counts
    them.  The shell starts tmsim, presses STOP, kills it, and passes the
    port as the first argument after --.
*/
:- use_module('../../prolog/robot').

check(Name, Goal) :-
    (   catch(Goal, E, (print_message(error, E), fail))
    ->  format("ok - ~w~n", [Name])
    ;   format("not ok - ~w~n", [Name])
    ).

port(P) :- current_prolog_flag(argv, [P|_]).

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
    robot_move(p(5,0,5,-90,0,1.5), p(5,0,0,-90,0,0), 15, _).

%   The shell presses STOP about 1.5 s into this move.
stop :-
    port(Port),
    robot_connect(Port),
    robot_move(p(5,0,0,-90,0,0), p(5,0,5,-90,0,0), 4, O),
    check('STOP: robot_move answers stopped(Actual)', O = stopped(_)),
    (   O = stopped(A)
    ->  check('STOP: Actual is where tmsim stopped', near_counts(A)),
        check('STOP: robot_read agrees', ( robot_read(R), near_counts(R) )),
        A = p(_,_,Z,_,_,_),
        check('STOP: a partial move (0 < z < 5)', (Z > 0, Z < 5))
    ;   true
    ),
    check('STOP: the next move goes on', robot_move(p(5,0,1,-90,0,0), p(5,0,5,-90,0,0), 15, ok)),
    check('STOP: and ends on the IK counts',
          ( robot:robot_counts(C), robot:robot_ik(p(5,0,5,-90,0,0), C) )).

%   The shell kills tmsim about 1.5 s into this move, then starts a new
%   one on the same link and creates the file named by the second argument.
lost :-
    port(Port),
    robot_connect(Port),
    robot_move(p(5,0,0,-90,0,0), p(5,0,5,-90,0,0), 4, O),
    check('hangup: robot_move answers lost(Reason)', O = lost(_)),
    check('hangup: motion is refused until robot_connect',
          robot_move(p(5,0,0,-90,0,0), p(5,0,0,-90,0,0), 15, lost(_))),
    check('hangup: a rejected point is still rejected',
          robot_move(p(5,0,0,-90,0,0), p(30,0,0,-90,0,0), 15, rejected(_))),
    current_prolog_flag(argv, [_, Flag|_]),
    wait_for(Flag, 100),
    check('hangup: robot_connect to the new tmsim', robot_connect(Port)),
    check('hangup: moves again', robot_move(p(5,0,0,-90,0,0), p(5,0,5,-90,0,0), 15, ok)),
    robot_disconnect,
    check('robot_disconnect', \+ robot_connected).

wait_for(F, N) :-
    (   exists_file(F) -> true
    ;   N > 0 -> sleep(0.1), N1 is N - 1, wait_for(F, N1)
    ;   true
    ).
