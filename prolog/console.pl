/*  console.pl -- the task report on the terminal: a listener on motion.pl.

    Prints what Appendices A and B print.  The report has two levels, and
    traceMoves/1 chooses between them; this one rule explains both
    transcripts of the same assemble task:

      task level (traceMoves(no), Appendix A): the narrative lines and the
        task's completion line ("Assembly Task: Completed.");
      motion level (traceMoves(yes), Appendix B): the narrative lines plus
        one report per arm motion -- "Moving FROM:/TO:" and the gripper
        rotation lines -- and no completion line: the trace of the last
        motion ends the report.

    The world listing of world/0 and the start-up banner are printed here
    too, so that the planner itself holds no text layout.
*/

:- module(console,
          [ console_listener/1,           % +Event
            console_set_trace/1,          % +Bool
            console_trace/1,              % -Bool
            console_print_world/1,        % +World
            console_banner/0,
            console_help/0
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled, for this file (issue 11)
:- use_module(library(apply)).
:- use_module(render).
:- use_module(world).

:- dynamic trace_on/0.

console_set_trace(true)  :- !, ( trace_on -> true ; assertz(trace_on) ).
console_set_trace(false) :- retractall(trace_on).

console_trace(B) :- ( trace_on -> B = true ; B = false ).

%!  console_listener(+Event) is det.
console_listener(say(F, As)) :- !,
    say(F, As).
console_listener(summary(F, As)) :- !,
    (   trace_on -> true ; say(F, As) ).
console_listener(moved(p(X0,Y0,Z0,_,_,_), p(X,Y,Z,_,_,_), Held)) :-
    trace_on, !,
    say("Moving FROM: ~w", [[X0,Y0,Z0]]),
    say("TO: ~w. Gripper holding ~w .", [[X,Y,Z], Held]).
console_listener(rotated(D, Held, _, _)) :-
    trace_on, !,
    say("Gripper rotated: ~w degrees.", [D]),
    (   Held == nothing -> true
    ;   say("Object in gripper (~w), also rotated.", [Held])
    ).
console_listener(task_failed(R, Undone)) :- !,
    format("Task failed: ~w.~n", [R]),
    (   Undone == []
    ->  true
    ;   maplist(goal_text, Undone, Ts),
        atomic_list_concat(Ts, ', ', U),
        format("Left undone: ~w.~n", [U])
    ).
console_listener(_).

say(F, As) :-
    maplist(display_arg, As, Ds),
    format(F, Ds), nl.

%!  console_print_world(+W) is det.  The listing of world/0 (Appendix A).
console_print_world(W) :-
    forall(world_object(W, N, Loc, Ori, Feat),
           ( say("~w is located at: ~w, oriented: ~w,", [N, Loc, Ori]),
             say("  features: ~w.", [Feat]) )),
    (   world_arm(W, [X,Y,Z], [P,R,G])
    ->  maplist(display_arg, [X,Y,Z,P,R,G], Ds),
        format("The arm is located at: [~w, ~w, ~w], Pitch=~w, Roll=~w, Grip=~w.~n", Ds)
    ;   format("The arm is located at: unknown (re-synchronise with connected(yes)).~n")
    ),
    nl,
    world_held(W, H),
    format("The gripper is holding: ~w.~n", [H]).

console_banner :-
    format("Planner by Keith Werkman. Version 1.2, 12/11/85~n~n").

%!  console_help is det.  The screen of Table 3-1, then this rebuild's additions.
console_help :-
    forall(help_line(L), format("~w~n", [L])).

help_line('*= Robot Planning Commands from Highest To Lowest Abstraction Level =*').
help_line('TASK : stack(A, B, C, [X,Y,Z]) - Stack A on B on C at loc [X,Y,Z].').
help_line('      assemble(A, B, [X,Y,Z]) - Assemble A and B at loc [X,Y,Z].').
help_line('OBJECT: putOn( A, B ) - Puts A on top of B.').
help_line('        fetchFromTo( A, [X,Y,Z] ) - Fetch A and place at [X,Y,Z].').
help_line('        mate( A, B ) - Fetch A and mate to B.').
help_line('        fasten( A, B ) - Glue A to B (A becomes part of B)').
help_line('        fetch( Object ) - Move arm to Object and grip.').
help_line('        placeAt( [X,Y,Z] ) - Move arm/grip contents to [X,Y,Z].').
help_line('ARM : approach( [X,Y,Z] ) - Safely move arm to [X,Y,Z].').
help_line('MOTION depart( DistReturned ) - Raise arm at least 5 in. in Z axis.').
help_line('CMDS moveArm( [X,Y,Z] ) - Move the arm directly to [X,Y,Z].').
help_line('      rotateGripper( Degrees ) - Rotate grip (& object) + or - Deg.').
help_line('      grip - Closes grip on object at grip loc.').
help_line('      unGrip - Opens grip & release grip contents.').
help_line('OTHER: world - Show the current world items.').
help_line('USER remove( Object ) - Removes an Object from the world.').
help_line('CMDS insert( Object ) - Inserts an Object into the world.').
help_line('      speed( 0..15 ) - Sets arm speed for next move.').
help_line('      connected( yes/no ) - Connect & Move/disconnect robot.').
help_line('      saveMoves( yes/no ) - Saves MIC moves to file MOVES.MIC.').
help_line('      traceMoves( yes/no ) - Toggle ON/OFF trace of arm motions.').
help_line('').
help_line('Also: initialize / initialize(File) - restart with the built-in or a file''s world;').
help_line('      insert(Name, [X,Y,Z], [L,W,H]); loc(Obj, Loc, Ori); feat(Obj, Feat);').
help_line('      saveMoves(File); robotPort(Path); autoAnswer(yes/no/ask);').
help_line('      safePlacement(yes/no); exitsys - leave.').
help_line('      world(svg(File)) - write a picture of the cell (top and side view, SVG) to File.').
