/*  ask.pl -- the planner's yes/no questions to the user.

    A question reads one line from standard input.  autoAnswer(yes|no)
    answers it without reading, printing the answer after the question so
    that a transcript reads as if it had been typed (Appendix F).  When
    input is not a terminal the answer read is echoed for the same reason.
    At end of input the answer is no.
*/

:- module(ask,
          [ ask_yes_no/2                  % +Mode, +Prompt
          ]).

%!  ask_yes_no(+Mode, +Prompt) is semidet.
%
%   Mode is yes, no or ask.  Succeeds when the answer is yes.
ask_yes_no(yes, Prompt) :- !,
    format("~w y~n", [Prompt]).
ask_yes_no(no, Prompt) :- !,
    format("~w n~n", [Prompt]),
    fail.
ask_yes_no(ask, Prompt) :-
    ask_(Prompt, 3).

ask_(Prompt, Tries) :-
    format("~w", [Prompt]), flush_output,
    read_line_to_string(user_input, Line),
    (   Line == end_of_file
    ->  format(" n~n"), fail
    ;   ( stream_property(user_input, tty(true)) -> true ; format(" ~w~n", [Line]) ),
        normalize_space(atom(A0), Line), downcase_atom(A0, A),
        (   memberchk(A, [y, yes]) -> true
        ;   memberchk(A, [n, no]) -> fail
        ;   Tries > 1
        ->  format("Please answer y or n.~n"),
            T is Tries - 1, ask_(Prompt, T)
        ;   fail
        )
    ).
