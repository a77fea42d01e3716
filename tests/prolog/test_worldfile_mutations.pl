/*  test_worldfile_mutations.pl -- world files mangled at random are refused, never thrown.

    Every world file of tests/worlds (good and bad) is mangled 150 times
    with a fixed seed: a character deleted, inserted or replaced, a line
    doubled or dropped, a number replaced by an extreme one (nan, inf,
    1e308, -0.0, a 40-digit integer), a name by a keyword or a quoted name
    with spaces.  worldfile_read/3 must answer each one with a world and no
    errors, or with no world and FILE:LINE:COL messages: never an
    exception, never a world with errors, never a message without a
    place.  (libFuzzer cannot see coverage inside Prolog, so this is the
    loader's fuzz test.)
*/
:- use_module(library(plunit)).
:- use_module(library(random)).
:- use_module(library(readutil)).
:- use_module('../../prolog/worldfile').
:- use_module('../../prolog/world').
:- use_module(util).                     % repo_path/2

mangle_world_files(Files, N) :-
    repo_path('tests/worlds', D1), repo_path('tests/worlds/bad', D2),
    findall(F, ( member(D, [D1, D2]), directory_files(D, Es), member(E, Es),
                 file_name_extension(_, pl, E), directory_file_path(D, E, F) ), Files0),
    sort(Files0, Files),
    length(Files, N).

mutation(S0, S) :-
    string_codes(S0, Cs0), length(Cs0, Len),
    random_between(1, 7, K),
    (   Len =:= 0 -> Cs = `x`
    ;   random_between(0, Len, I), mutate(K, I, Cs0, Cs)
    ),
    string_codes(S, Cs).

mutate(1, I, Cs0, Cs) :- length(P, I), ( append(P, [_|R], Cs0) -> append(P, R, Cs) ; Cs = Cs0 ).
mutate(2, I, Cs0, Cs) :- random_member(C, `()[],.'"%0123456789-eE \n\t\\az_`), length(P, I),
    append(P, R, Cs0), append(P, [C|R], Cs).
mutate(3, I, Cs0, Cs) :- random_member(C, `)(.,]['"9-`), length(P, I),
    ( append(P, [_|R], Cs0) -> append(P, [C|R], Cs) ; Cs = Cs0 ).
mutate(4, _, Cs0, Cs) :- split_lines(Cs0, Ls), random_member(L, Ls), atom_codes(L, LC),
    append(Cs0, [0'\n|LC], Cs).
mutate(5, _, Cs0, Cs) :- split_lines(Cs0, Ls), ( Ls = [_|_] -> random_select(_, Ls, Ls1) ; Ls1 = Ls ),
    atomic_list_concat(Ls1, '\n', A), atom_codes(A, Cs).
mutate(6, _, Cs0, Cs) :-               % a number becomes an extreme one
    random_member(X, ["nan", "inf", "1.0e308", "-0.0", "1234567890123456789012345678901234567890", "-1e-320"]),
    string_codes(S0, Cs0),
    (   re_number(S0, B, L) -> sub_string(S0, 0, B, _, Pre), B1 is B + L, sub_string(S0, B1, _, 0, Post),
        atomics_to_string([Pre, X, Post], S), string_codes(S, Cs)
    ;   Cs = Cs0
    ).
mutate(7, _, Cs0, Cs) :-               % a name becomes a keyword, or has spaces
    random_member(X, ["nothing", "none", "''", "'a b'", "' lead'", "'\\t'"]),
    string_codes(S0, Cs0),
    (   sub_string(S0, B, 5, _, "part1") -> sub_string(S0, 0, B, _, Pre), B1 is B + 5,
        sub_string(S0, B1, _, 0, Post), atomics_to_string([Pre, X, Post], S), string_codes(S, Cs)
    ;   Cs = Cs0
    ).

split_lines(Cs, Ls) :- atom_codes(A, Cs), atomic_list_concat(Ls, '\n', A).

%   The first number in S (a digit run), at B with length L.
re_number(S, B, L) :-
    string_codes(S, Cs), nth0(B, Cs, C), code_type(C, digit), !,
    length(P, B), append(P, R, Cs), take_digits(R, Ds), length(Ds, L).
take_digits([C|Cs], [C|Ds]) :- ( code_type(C, digit) ; C == 0'. ), !, take_digits(Cs, Ds).
take_digits(_, []).

%   No errors: a world the planner's own rules accept.  Errors: each one
%   names the place (worldfile_load/2 then refuses the file; what
%   worldfile_read/3 binds W to is not used).
sound_answer(_, W, []) :- !, nonvar(W), \+ world:world_problem(W, _).
sound_answer(F, _, Errs) :-
    Errs = [_|_],
    forall(member(E, Errs), ( atom_concat(F, Rest, E), sub_atom(Rest, 0, 1, _, ':') )).

:- begin_tests(worldfile_mutations).

test(mangled_world_files_are_answered_never_thrown) :-
    set_random(seed(20261216)),
    mangle_world_files(Files, NF), NF > 5,
    tmp_file_stream(text, Tmp, S0), close(S0),
    aggregate_all(count,
        ( member(F, Files), read_file_to_string(F, Text, []),
          between(1, 150, _),
          mutation(Text, M1), mutation(M1, M),
          setup_call_cleanup(open(Tmp, write, O), write(O, M), close(O)),
          catch(worldfile_read(Tmp, W, Errs), E, true),
          (   nonvar(E) -> format(user_error, "~q threw ~q on:~n~s~n", [F, E, M]), fail
          ;   sound_answer(Tmp, W, Errs) -> true
          ;   format(user_error, "~q gave an unsound answer ~q on:~n~s~n", [F, W-Errs, M]), fail
          ) ),
        Good),
    delete_file(Tmp),
    Total is NF * 150,
    assertion(Good =:= Total).

:- end_tests(worldfile_mutations).
