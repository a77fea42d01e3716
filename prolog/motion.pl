/*  motion.pl -- the one interface every motion primitive goes through.

    The rule base (planner.pl) decides *what* happens; it never prints,
    writes files or talks to a serial port itself.  It reports each step as
    an event, and performs each arm motion through the actuator:

      - events go to every listener, in registration order: the console
        report (console.pl), the MOVES.MIC log (miclog.pl), and anything a
        user or test adds with motion_add_listener/2;
      - motions go to the actuator, which is the real arm through CALC when
        connected(yes) (robot.pl), and "always succeeds" offline.  The
        actuator answers where the arm really ended, so the world model
        follows the arm, not the plan.

    Events (points are p(X,Y,Z,Pitch,Roll,Grip)):
      say(Format, Args)              a line of the task report
      summary(Format, Args)          a task's completion line
      comment(Kind, Format, Args)    a MOVES.MIC comment, Kind plain|correction
      task_started(Goal)             a user task began (outermost call)
      task_done(Goal)                that user task ended well (planner.pl's
                                     run_user_task/2, the one place)
      subtask_started(Kind)          a subtask of the running task began, and
      subtask_ended(Kind, Status)    ended, Status done|failed (planner.pl's
                                     subtask/2, the one place).  Kind:
                                     fetchFromTo(A, Dest) Dest dest([X,Y,Z]),
                                       on(B) or top_spot(Cleared, A)
                                     putOn(A, B)  fetch(A)  placeAt([X,Y,Z])
                                     clear_top(A)      clear what rests on A
                                     store(Held, For)  put the held part away
                                                       to fetch For
                                     clear_spot([X,Y,Z], A)  clear a spot for
                                                       A (the assembly flag)
                                     restore(A, [X,Y,Z])  take A again, to
                                                       the cleared spot
                                     approach([X,Y,Z])  depart  rotate(Deg)
                                     mate(A, B)  twist(A)  fasten(A, B)
      request_started(Sentence, Clause, Goals)
                                     Pragma (pragma.pl) performs one English
                                     clause: the line as typed, the clause's
                                     words, its planner goals; and
      request_ended(Status)          it ended, Status ok|failed
      motion_started(From, To, Speed) the actuator is about to move the arm
                                     (offline too; never in a rehearsal)
      moved(From, To, Held)          the arm moved
      opened(From, To)               the gripper opened (MIC `open`)
      gripped(From, To, Width)       the gripper closed on Width (MIC `grip`)
      rotated(Degrees, Held, From, To)
      task_failed(Reason, Undone)    a user task failed; Undone: subtasks not done
*/

:- module(motion,
          [ motion_add_listener/2,        % +Id, :Goal
            motion_remove_listener/1,     % +Id
            motion_notify/1,              % +Event
            motion_set_actuator/1,        % :Goal or none
            motion_actuate/4,             % +From, +To, +Speed, -Outcome
            motion_rehearse/1,            % :Goal
            motion_set_stop_check/1,      % :Goal
            motion_rehearsing/0,
            exception_text/2              % +Exception, -Text
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled, for this file (issue 11)

:- meta_predicate motion_add_listener(+, 1), motion_set_actuator(:), motion_rehearse(0),
                  motion_set_stop_check(0).

:- use_module(library(apply)).
:- use_module(library(lists)).

:- dynamic listener/2, actuator/1, rehearsing/0, stop_check/1.

%!  motion_add_listener(+Id, :Goal) is det.
%
%   call(Goal, Event) runs for every event.  Re-adding an Id replaces it.
motion_add_listener(Id, Goal) :-
    retractall(listener(Id, _)),
    assertz(listener(Id, Goal)),
    compile_dispatch.

motion_remove_listener(Id) :-
    retractall(listener(Id, _)),
    compile_dispatch.

%!  motion_notify(+Event) is det.
%
%   A listener that fails or raises is reported and does not stop the
%   others or the task.
motion_notify(_) :- rehearsing, !.
motion_notify(Event) :- dispatch(Event).

/* Every motion sends several events to every listener, so the listeners
   are called from one clause, rebuilt when one is added or removed:

       dispatch(E) :- ( catch(console:console_listener(E), X, heard(console, X)) -> true ; true ),
                      ( catch(miclog:miclog_listener(E), X, heard(miclog, X)) -> true ; true ), ...

   which calls each goal directly, in registration order (looking the
   listeners up and building each call per event cost a third of a
   motion's time; issue 11). */
:- dynamic dispatch/1.
dispatch(_).

compile_dispatch :-
    findall(Id-G, listener(Id, G), Ls),
    foldl(dispatch_goal(E), Ls, true, Body),
    retractall(dispatch(_)),
    assertz((dispatch(E) :- Body)).

dispatch_goal(E, Id-G0, B0, (B0, (catch(M:G, X, motion:heard(Id, X)) -> true ; true))) :-
    strip_module(G0, M, P),
    P =.. L0, append(L0, [E], L1), G =.. L1.

heard(Id, E) :-
    print_message(warning, format("listener ~w: ~q", [Id, E])).

%!  motion_set_actuator(:Goal) is det.
%
%   call(Goal, From, To, Speed, Outcome) performs a motion.  `none` (or
%   Module:none) returns to offline planning.
motion_set_actuator(_:none) :- !,
    retractall(actuator(_)).
motion_set_actuator(G) :-
    retractall(actuator(_)),
    assertz(actuator(G)).

%!  motion_set_stop_check(:Goal) is det.
%
%   call(Goal) succeeds when the user asked the arm to stop (Ctrl-C in
%   rvg); it is tried before every motion, which then does not start.
motion_set_stop_check(G) :-
    retractall(stop_check(_)), assertz(stop_check(G)).

%!  motion_actuate(+From, +To, +Speed, -Outcome) is det.
%
%   Outcome is ok, rejected(Reason), stopped(ActualPoint) (the STOP key,
%   from an actuator that names no fault), stopped(ActualPoint,
%   fault(Kind, Moved, Text)) (CALC: Kind joint_limit, stop_key, garbled,
%   timeout, noise, duplicate ...; Moved none, part or all), lost(Reason)
%   or lost(fault(Kind, unknown, Text)) (the position is unknown), or
%   interrupted when the stop check fired before the motion started (the
%   arm is still at From).  docs/calc.md has the table of faults.
motion_actuate(_, _, _, ok) :- rehearsing, !.
motion_actuate(_, _, _, interrupted) :-
    stop_check(G), catch(G, _, fail), !.
motion_actuate(From, To, Speed, Outcome) :-
    motion_notify(motion_started(From, To, Speed)),
    (   actuator(G)
    ->  catch(call(G, From, To, Speed, Outcome0), E,
              ( exception_text(E, Text), Outcome0 = lost(Text) )),
        (   nonvar(Outcome0) -> Outcome = Outcome0 ; Outcome = lost('actuator gave no answer') )
    ;   Outcome = ok
    ).

%!  motion_rehearse(:Goal) is semidet.
%
%   Runs Goal as a rehearsal: no listener hears an event (no report, no
%   MOVES.MIC) and the actuator is not called (every motion succeeds
%   where the plan puts it, as offline).  The planner's range checks and
%   CALC's kinematic checks still run, so a rehearsal fails where the
%   real run would fail before sending a motion.  Pragma rehearses a
%   whole request before it moves anything.
motion_rehearse(G) :-
    (   rehearsing
    ->  call(G)
    ;   setup_call_cleanup(assertz(rehearsing), G, retractall(rehearsing))
    ).

%!  motion_rehearsing is semidet.  True inside motion_rehearse/1.
motion_rehearsing :- rehearsing.

%!  exception_text(+E, -Text) is det.  One line for an exception.
exception_text(error(robot(Msg), _), Msg) :- !.
exception_text(E, Text) :-
    format(atom(Text), "~q", [E]).
