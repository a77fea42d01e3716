:- module(robot,
          [ robot_available/0,            %
            robot_check/2,                % +Point, -Verdict
            robot_connect/1,              % +Port
            robot_disconnect/0,           %
            robot_connected/0,            %
            robot_move/4,                 % +From, +To, +Speed, -Outcome
            robot_read/1,                 % -Point
            robot_grip_agrees/2,          % +Grip, +Width
            robot_links/2,                % +Point, -Links
            robot_path/4                  % +From, +To, +N, -Frames
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled, for this file (issue 11)
:- autoload(library(error), [must_be/2, type_error/2]).
:- autoload(library(shlib), [load_foreign_library/1]).
:- autoload(library(lists), [member/2]).

/** <module> CALC: the planner's link to the TeachMover

The thesis's CALC (§3.2.1) takes the planner's current and next arm point,
range-checks the next one, converts it to motor steps, sends them to the
TeachMover and waits for the handshake; after an emergency stop it reads
back where the arm really is.  This module is that interface; the work is
done in C by calc/calc.so (calc_core.c, tm_proto.c, tm_kin.c), loaded
with load_foreign_library/1 on first use.

Points are p(X,Y,Z,Pitch,Roll,Grip): inches, degrees, inches.  Speeds
are the planner's speed/1 scale, 0..15, sent as the @STEP speed byte
16*Speed (15 -> 240, the fastest; Appendix E's 221 lies between 13 and 14).

Every move, opening and gripping included (the planner turns them into
moves of the grip coordinate), is one `@STEP`: the absolute motor counts
of the target point, from the same kinematics micc uses for @QWRITE,
minus the arm's registers, so no rounding drift accumulates.  @CLOSE is
not used for gripping because it leaves the fingers wherever the object
stops them, while the planner's world model holds the grip width it
planned; the thesis's planner also "only issues STEP commands".

calc.so is searched for as $CALC_SO, then ../calc/calc.so beside this
file's directory (the source tree), then ../../../lib/rvg/calc.so (the
installed layout, `make install`), then foreign(calc) on the library
path.
*/

:- dynamic calc_state/1.                  % loaded | absent

%!  robot_available is semidet.
%
%   True when calc.so loads, so that kinematic checks can run even with
%   no arm attached.  The outcome is remembered.
robot_available :-
    (   calc_state(S)
    ->  S == loaded
    ;   calc_candidate(Lib),
        catch(load_foreign_library(Lib), _, fail)
    ->  assertz(calc_state(loaded))
    ;   assertz(calc_state(absent)),
        fail
    ).

calc_candidate(Lib) :-
    getenv('CALC_SO', Lib0),
    atom_string(Lib, Lib0).
calc_candidate(Lib) :-
    source_file(robot:robot_available, File),
    file_directory_name(File, Dir),
    member(Rel, ['../calc/calc.so', '../../../lib/rvg/calc.so']),
    atomic_list_concat([Dir, '/', Rel], Lib0),   % not filesex: its predicate_options cost 20 ms
    absolute_file_name(Lib0, Lib),
    exists_file(Lib).
calc_candidate(foreign(calc)).

must_have_calc :-
    (   robot_available
    ->  true
    ;   throw(error(robot('CALC is not available (build calc/calc.so with make)'), _))
    ).

%!  robot_check(+Point, -Verdict) is det.
%
%   Pure kinematics, no port: Verdict is `ok` or rejected(Reason), Reason
%   an atom naming the limit broken, such as 'beyond reach'.
%
%   @error type_error(p/6 point, Point)
%   @error robot(Message) if calc.so is not available
robot_check(Point, Verdict) :-
    must_be_point(Point),
    must_have_calc,
    calc_check(Point, Verdict).

%!  robot_connect(+Port) is det.
%
%   Opens Port (a tmsim pty path or its --link, /dev/ttyUSB0, ...) and
%   synchronises by reading the arm's registers with @READ; robot_read/1
%   then says where the arm is.  Closes any earlier connection first, and
%   clears a lost position.
%
%   @error robot(Message) when the port cannot be opened or nothing answers
robot_connect(Port) :-
    must_be(atomic, Port),
    must_have_calc,
    calc_connect(Port, Result),
    (   Result == ok
    ->  true
    ;   Result = error(Msg),
        throw(error(robot(Msg), context(robot_connect/1, Port)))
    ).

%!  robot_disconnect is det.
%
%   Closes the port, if one is open.
robot_disconnect :-
    (   robot_available -> calc_disconnect ; true ).

%!  robot_connected is semidet.
%
%   True while a port is open.
robot_connected :-
    robot_available,
    calc_connected.

%!  robot_move(+From, +To, +Speed, -Outcome) is det.
%
%   Moves the arm to To with one @STEP at Speed (0..15).  To is checked
%   with the kinematics first; From is the planner's idea of where the arm
%   is and is only validated: the move is computed from the arm's own
%   registers, which are the truth.  Outcome is one of
%
%     - ok: the arm answered "done" and its registers, read back, are
%       To's counts
%     - rejected(Reason): the kinematics refused To; nothing was sent
%     - stopped(Actual, fault(Kind, Moved, Text)): the move went wrong
%       but the registers could be read back with @READ; Actual is their
%       point, where the arm really is.  Kind names the fault:
%         joint_limit  reply 0: the controller refused or cut the move short
%         stop_key     reply 2: the STOP key on the pendant
%         garbled      a reply that is no status line, partial or overlong
%         timeout      no reply in time (a silent arm)
%         noise        stray bytes while no command was outstanding
%         duplicate    two replies to one command, or a "done" too early
%         line_error   any other error of the serial line
%       Moved is none (the arm did not move), part (it stopped on the
%       way), all (it got to To, but the move was not confirmed) or
%       unknown.  Text is the message, the fault's words first: 'joint
%       limit (the controller cut the move short)'.
%     - lost(fault(Kind, unknown, Text)): the position is unknown: it
%       could not be read back (Kind one of the above, or hangup: the
%       line closed, or not_connected), or Kind is restart: the
%       registers read back off the move's path (zero after the
%       controller restarted), so they no longer say where the arm is.
%       Motion is refused until robot_connect/1; robot_read/1 still
%       reads the registers
%
%   @error type_error(p/6 point, From/To)
%   @error type_error(between(0,15), Speed)
robot_move(From, To, Speed, Outcome) :-
    must_be_point(From),
    must_be_point(To),
    must_be(between(0, 15), Speed),
    must_have_calc,
    calc_move(To, Speed, Outcome).

%!  robot_read(-Point) is det.
%
%   Point is where the arm is: the forward kinematics of its registers.
%   Its sixth argument is the gripper opening the registers say, in
%   inches: compare it with the model's held part with
%   robot_grip_agrees/2 (after a controller restart it reads 0).
%
%   @error robot(Message) when not connected or the arm does not answer
robot_read(Point) :-
    must_have_calc,
    calc_read(Result, _Counts),
    (   Result = error(Msg)
    ->  throw(error(robot(Msg), context(robot_read/1, _)))
    ;   Point = Result
    ).

%!  robot_grip_agrees(+Grip, +Width) is semidet.
%
%   True when Grip, a gripper opening read back (the sixth argument of
%   robot_read/1's point), is Width inches to within 0.01 in: what the
%   registers say agrees with a model that holds a part Width wide (or,
%   with Width 0, nothing in a closed gripper).  A gripper is set to the
%   held part's width by one @STEP and read back within one half-step
%   (1/370.9 in), so anything further off means the registers changed
%   behind the model's back: a controller restart, or the pendant.
robot_grip_agrees(Grip, Width) :-
    must_be(number, Grip),
    must_be(number, Width),
    abs(Grip - Width) =< 0.01.

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Not exported: for the calc tests and for use by hand.
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  robot_counts(-Counts) is det.
%
%   The arm's six motor registers, as @READ returns them.
robot_counts(Counts) :-
    must_have_calc,
    calc_read(Result, Counts),
    (   Result = error(Msg) -> throw(error(robot(Msg), _)) ; true ).

%!  robot_ik(+Point, -Counts) is det.
%
%   Counts are the absolute motor counts of Point, or rejected(Reason).
robot_ik(Point, Counts) :-
    must_be_point(Point),
    must_have_calc,
    calc_ik(Point, Counts).

%!  robot_links(+Point, -Links) is det.
%
%   Where the arm's parts are at Point, from CALC's forward kinematics,
%   for drawing it: links(Base, Shoulder, Elbow, Wrist, Tip, Finger1,
%   Finger2, Grip), each point [X,Y,Z] in inches; or rejected(Reason)
%   when the arm cannot take Point.
robot_links(Point, Links) :-
    must_be_point(Point),
    must_have_calc,
    calc_links(Point, Links).

%!  robot_path(+From, +To, +N, -Frames) is det.
%
%   The N+1 links/8 terms of the arm along the motion From -> To, as
%   the arm makes it (every motor's count moves in proportion), or
%   rejected(Reason).  N is 1..10000.
robot_path(From, To, N, Frames) :-
    must_be_point(From),
    must_be_point(To),
    must_be(between(1, 10000), N),
    must_have_calc,
    calc_path(From, To, N, Frames).

%!  robot_close(-Outcome) is det.
%
%   @CLOSE: close the gripper on whatever is between the fingers.
robot_close(Outcome) :-
    must_have_calc,
    calc_close(Outcome).

:- multifile prolog:error_message//1.

prolog:error_message(robot(Msg)) -->
    [ 'TeachMover: ~w'-[Msg] ].

must_be_point(P) :-
    (   P = p(X,Y,Z,Pi,R,G),
        number(X), number(Y), number(Z), number(Pi), number(R), number(G)
    ->  true
    ;   type_error('p/6 point', P)
    ).
