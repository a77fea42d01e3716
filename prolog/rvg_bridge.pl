/*  rvg_bridge.pl -- what the rvg English shell needs from the planner.

    The rvg binary (rvg-c/) embeds SWI-Prolog and talks to the planner
    only through this module, with text in and text out, so the C side
    needs no knowledge of Prolog terms:

      snapshot(-Text)            the world as lines the C side reads:
                                   obj NAME X Y Z P R G L W H key=value ...
                                   arm X Y Z P R G
                                   holding NAME
      run_text(+GoalText, +Quiet, -Result)
                                 parse GoalText, call it in module planner
                                 with errors caught; Result is the string
                                 "ok", "fail:REASON" or "error:MESSAGE".
                                 Quiet = true hides the planner's output.

    Everything else is the planner's public interface (planner.pl).
*/
:- module(rvg_bridge,
          [ snapshot/1,                   % -Text
            run_text/3                    % +GoalText, +Quiet, -Result
          ]).
:- use_module(planner).

%!  snapshot(-Text) is det.
snapshot(Text) :-
    with_output_to(string(Text), dump_world).

dump_world :-
    forall(planner:loc(O, [X,Y,Z], [P,R,G]),
           (   (   planner:feat(O, [L,W,H]) -> true ; L = 0, W = 0, H = 0 ),
               format("obj ~w ~w ~w ~w ~w ~w ~w ~w ~w ~w", [O,X,Y,Z,P,R,G,L,W,H]),
               forall(planner:attr(O, K, V), format(" ~w=~w", [K, V])),
               nl
           )),
    (   planner:arm([AX,AY,AZ], [AP,AR,AG])
    ->  format("arm ~w ~w ~w ~w ~w ~w~n", [AX,AY,AZ,AP,AR,AG])
    ;   true
    ),
    (   planner:holding(Held) -> format("holding ~w~n", [Held]) ; true ).

%!  run_text(+GoalText, +Quiet, -Result) is det.
run_text(Text, Quiet, Result) :-
    catch(term_string(Goal, Text), E, true),
    (   nonvar(E)
    ->  message_to_string(E, Msg), string_concat("error:", Msg, Result)
    ;   leaves_prolog(Goal)
    ->  Result = "error:halt and exitsys would end rvg; say quit"
    ;   Quiet == true
    ->  with_output_to(string(_), call_goal(Goal, Result))
    ;   call_goal(Goal, Result)
    ),
    flush_output(user_output).

%   halt/0,1 and exitsys/0 would end the embedding process from inside a
%   query; they are refused (the shell's "quit" leaves cleanly).
leaves_prolog(Goal) :-
    sub_term(T, Goal), nonvar(T),
    ( T == halt ; T = halt(_) ; T == exitsys ), !.

call_goal(Goal, Result) :-
    catch(( planner:Goal -> R = ok ; R = failed ), E, R = error(E)),
    (   R == ok -> Result = "ok"
    ;   R == failed
    ->  (   catch(planner:last_failure(Why), _, fail), nonvar(Why), Why \== none
        ->  format(string(Result), "fail:~w", [Why])
        ;   Result = "fail:"
        )
    ;   R = error(Err),
        message_to_string(Err, Msg),
        string_concat("error:", Msg, Result)
    ).

message_to_string(E, S) :-
    catch(( message_to_codes(E, Codes) -> string_codes(S, Codes) ; term_string(E, S) ),
          _, term_string(E, S)).

message_to_codes(E, Codes) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).
