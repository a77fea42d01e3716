/*  ask.pl -- the planner's yes/no questions to the user.

    A question reads one line from standard input.  autoAnswer(yes|no)
    answers it without reading, printing the answer after the question so
    that a transcript reads as if it had been typed (Appendix F).  When
    input is not a terminal the answer read is echoed for the same reason.
    At end of input the answer is no.

    Two ways for Pragma to put the questions before anything moves: a
    rehearsal records the questions it meets (answering yes) with
    ask_rehearsal/3, and the real run replays the answers the user gave
    with ask_with_answers/2, printing them like autoAnswer does.  An
    embedding program (rvg) reads the lines itself: ask_set_reader/1.
*/

:- module(ask,
          [ ask_yes_no/2,                 % +Mode, +Prompt
            ask_rehearsal/3,              % +Mode, :Goal, -Questions
            ask_with_answers/2,           % +Answers, :Goal
            ask_set_reader/1,             % :Reader
            ask_reader/1                  % -Reader
          ]).

:- use_module(library(lists), [reverse/2]).
:- autoload(library(readutil), [read_line_to_string/2]).

:- meta_predicate ask_rehearsal(+, 0, -), ask_with_answers(+, 0), ask_set_reader(2).

:- dynamic recording/1, scripted/1, reader/1.

%!  ask_set_reader(:Reader) is det.
%
%   call(Reader, Prompt, Line) prints Prompt and reads a line (a string)
%   or end_of_file.  Without one, user_input is read.
ask_set_reader(R) :-
    retractall(reader(_)), assertz(reader(R)).

%!  ask_reader(-Reader) is det.
%
%   The reader set by ask_set_reader/1, or `none` (user_input is read).
ask_reader(R) :-
    (   reader(R0) -> R = R0 ; R = none ).

%!  ask_rehearsal(+Mode, :Goal, -Questions) is semidet.
%
%   Runs Goal with every question answered without asking: Mode record
%   answers yes and collects the prompts in Questions, in order; yes or
%   no answer so.
ask_rehearsal(Mode, G, Qs) :-
    (   Mode == record
    ->  nb_setval(ask_recorded, []),
        setup_call_cleanup(asserta(recording(record), Ref), G, erase(Ref)),
        nb_getval(ask_recorded, Qs0), reverse(Qs0, Qs)
    ;   setup_call_cleanup(asserta(recording(Mode), Ref), G, erase(Ref)),
        Qs = []
    ).

%!  ask_with_answers(+Answers, :Goal) is semidet.
%
%   Runs Goal; its questions take their answers from Answers in order
%   (yes or no), then are asked as usual.
ask_with_answers(As, G) :-
    nb_setval(ask_script, As),
    setup_call_cleanup(asserta(scripted(on), Ref), G, ( erase(Ref), nb_setval(ask_script, []) )).

%!  ask_yes_no(+Mode, +Prompt) is semidet.
%
%   Mode is yes, no or ask.  Succeeds when the answer is yes.
ask_yes_no(_, Prompt) :-
    recording(R), !,
    (   R == record
    ->  nb_getval(ask_recorded, Qs), b_setval(dummy, 0),
        nb_setval(ask_recorded, [Prompt|Qs])
    ;   R == no
    ->  fail
    ;   true
    ).
ask_yes_no(_, Prompt) :-
    scripted(on), nb_getval(ask_script, [A|As]), !,
    nb_setval(ask_script, As),
    ask_yes_no(A, Prompt).
ask_yes_no(yes, Prompt) :- !,
    format("~w y~n", [Prompt]).
ask_yes_no(no, Prompt) :- !,
    format("~w n~n", [Prompt]),
    fail.
ask_yes_no(ask, Prompt) :-
    ask_(Prompt, 3).

ask_(Prompt, Tries) :-
    read_reply(Prompt, Line),
    (   Line == end_of_file
    ->  format(" n~n"), fail
    ;   normalize_space(atom(A0), Line), downcase_atom(A0, A),
        (   memberchk(A, [y, yes]) -> true
        ;   memberchk(A, [n, no]) -> fail
        ;   Tries > 1
        ->  format("Please answer y or n.~n"),
            T is Tries - 1, ask_(Prompt, T)
        ;   fail
        )
    ).

read_reply(Prompt, Line) :-
    (   reader(R)
    ->  call(R, Prompt, Line)
    ;   format("~w", [Prompt]), flush_output,
        read_line_to_string(user_input, Line),
        (   Line \== end_of_file, \+ stream_property(user_input, tty(true))
        ->  format(" ~w~n", [Line])
        ;   true
        )
    ).
