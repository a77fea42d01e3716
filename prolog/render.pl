/*  render.pl -- numbers, points and goals as the thesis prints them.

    Pure text rendering shared by the console report and the MOVES.MIC log.
    The appendices print integral values without a fraction ([8,0,0], even
    when the user typed 8.0) and others in their shortest form
    ([3.75,4.25,0]); MOVES.MIC prints two decimals; its header echoes the
    task the way Appendix C does ("ASSEMBLE( Part1, Part2, [8.0, 0.0, 0.0] )").
    The English shell echoes the numbers a user typed with every digit
    (exact_num_text/2).
*/

:- module(render,
          [ num_text/2,                   % +Number, -Atom
            list_text/2,                  % +Numbers, -Atom   "[8,0,0]"
            exact_num_text/2,             % +Number, -Atom
            exact_list_text/2,            % +Numbers, -Atom   "[6.1234567,0,0]"
            display_arg/2,                % +Term, -Display
            fixed2/2,                     % +Number, -Atom   "8.00"
            goal_header_text/2,           % +Goal, -Atom
            goal_text/2                   % +Goal, -Atom   "putOn(part2, part3)"
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled, for this file (issue 11)
:- use_module(library(apply)).
:- use_module(library(lists)).

%!  num_text(+N, -Text) is det.
%
%   Rounds away floating-point noise (1e-6), then prints an integral value
%   as an integer and any other in Prolog's shortest float syntax.
num_text(N, Text) :-
    (   integer(N) -> atom_number(Text, N)
    ;   \+ N =:= N -> Text = nan
    ;   N > 1.7976931348623157e308 -> Text = inf
    ;   N < -1.7976931348623157e308 -> Text = '-inf'
    ;   abs(N) > 1.0e15 -> format(atom(Text), "~w", [N])
    ;   num_text_(N, Text)
    ).

%   Beyond 1e15 there is no fraction left to round; infinities print as
%   SWI-Prolog writes them (inf, -inf), NaN as nan: a report never fails
%   on a number.
num_text_(N, Text) :-
    R is round(N * 1000000) / 1000000,
    (   R =:= truncate(R)
    ->  I is truncate(R), atom_number(Text, I)
    ;   F is float(R), format(atom(Text), "~w", [F])
    ).

%!  list_text(+Numbers, -Text) is det.
list_text(Ns, Text) :-
    maplist(num_text, Ns, Ts),
    bracketed(Ts, Text).

%!  exact_num_text(+N, -Text) is det.
%
%   As num_text/2, but every digit the number has is kept: only binary
%   noise (1e-12) is rounded away.  Pragma's answers use it, so a user who
%   typed 6.1234567 reads 6.1234567.
exact_num_text(N, Text) :-
    (   ( integer(N) ; \+ N =:= N ; abs(N) > 1.0e15 )
    ->  num_text(N, Text)
    ;   abs(N - round(N)) < 1.0e-12
    ->  I is round(N), atom_number(Text, I)
    ;   R is round(N * 1.0e12) / 1.0e12, format(atom(Text), "~w", [R])
    ).

%!  exact_list_text(+Numbers, -Text) is det.
exact_list_text(Ns, Text) :-
    maplist(exact_num_text, Ns, Ts),
    bracketed(Ts, Text).

bracketed(Ts, Text) :-
    atomic_list_concat(Ts, ',', Inner),
    atomic_list_concat(['[', Inner, ']'], Text).

%!  display_arg(+Term, -Display) is det.
%
%   What a message argument looks like on the console: numbers and lists
%   of numbers in the thesis's form, anything else as is.
display_arg(T, D) :-
    (   number(T) -> num_text(T, D)
    ;   is_list(T), T \== [], maplist(number, T) -> list_text(T, D)
    ;   D = T
    ).

%!  fixed2(+N, -Text) is det.  Two decimals, never "-0.00".
fixed2(N, Text) :-
    (   float(N), ( \+ N =:= N ; abs(N) > 1.0e300 ) -> num_text(N, Text)
    ;   (   abs(N) < 0.005 -> M = 0.0 ; M = N ),
        format(atom(Text), "~2f", [M])
    ).

%!  goal_header_text(+Goal, -Text) is det.
%
%   "assemble(part1,part2,[8,0,0])" -> "ASSEMBLE( Part1, Part2, [8.0, 0.0, 0.0] )".
goal_header_text(Goal, Text) :-
    (   compound(Goal)
    ->  compound_name_arguments(Goal, Name, Args),
        upcase_atom(Name, UName),
        maplist(header_arg, Args, As),
        atomic_list_concat(As, ', ', Inner),
        format(atom(Text), "~w( ~w )", [UName, Inner])
    ;   upcase_atom(Goal, Text)
    ).

header_arg(A, T) :-
    (   is_list(A)
    ->  maplist(header_arg, A, Ts),
        atomic_list_concat(Ts, ', ', Inner),
        atomic_list_concat(['[', Inner, ']'], T)
    ;   number(A)
    ->  num_text(A, T0),
        (   sub_atom(T0, _, _, _, '.') -> T = T0 ; atom_concat(T0, '.0', T) )
    ;   atom(A)
    ->  capitalise(A, T)
    ;   format(atom(T), "~w", [A])
    ).

capitalise(A, T) :-
    (   sub_atom(A, 0, 1, _, C), sub_atom(A, 1, _, 0, Rest)
    ->  upcase_atom(C, UC), atom_concat(UC, Rest, T)
    ;   T = A
    ).

%!  goal_text(+Goal, -Text) is det.
%
%   A subtask as a user would type it, numbers as the thesis prints them,
%   a name that needs quotes in Prolog quoted ('My Part').
goal_text(G, T) :-
    (   compound(G)
    ->  compound_name_arguments(G, N, As),
        maplist(goal_arg_text, As, Xs),
        atomic_list_concat(Xs, ', ', Inner),
        format(atom(T), "~w(~w)", [N, Inner])
    ;   format(atom(T), "~w", [G])
    ).

goal_arg_text(A, X) :-
    (   atom(A) -> format(atom(X), "~q", [A])
    ;   display_arg(A, D), format(atom(X), "~w", [D])
    ).
