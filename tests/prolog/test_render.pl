:- use_module('../../prolog/render').
:- begin_tests(render).

test(integral_floats_print_as_integers) :-
    num_text(8.0, T), T == '8'.
test(fractions_print_shortest) :-
    list_text([3.75, 4.25, 0.0], T), T == '[3.75,4.25,0]'.
test(noise_is_rounded_away) :-
    X is 0.1 + 0.2, num_text(X, T), T == '0.3'.
test(negative) :-
    list_text([5, -5, 0], T), T == '[5,-5,0]'.
test(two_decimals_never_negative_zero) :-
    fixed2(-0.0001, A), A == '0.00', fixed2(-90, B), B == '-90.00', fixed2(1.5, C), C == '1.50'.
test(header_text_as_appendix_c) :-
    goal_header_text(assemble(part1, part2, [8.0, 0.0, 0.0]), T),
    T == 'ASSEMBLE( Part1, Part2, [8.0, 0.0, 0.0] )'.
test(header_text_integers_get_a_decimal) :-
    goal_header_text(stack(part1, part2, part3, [3, 3.75, 0]), T),
    T == 'STACK( Part1, Part2, Part3, [3.0, 3.75, 0.0] )'.

%   Issue 13: a report never fails on a number.  num_text/2 used to raise
%   float_overflow on 1e308 (round(N*1e6)) and `undefined` on NaN.
test(huge_and_non_finite_numbers_print) :-
    Nan is nan, Inf is inf, NInf is -inf,
    num_text(1.0e308, A), A == '1.0e+308',
    num_text(Nan, B), B == nan,
    num_text(Inf, C), C == inf,
    num_text(NInf, D), D == '-inf',
    list_text([1.0e308, 0, Nan], E), E == '[1.0e+308,0,nan]',
    fixed2(Nan, F), F == nan.
test(goal_text_quotes_names_that_need_it) :-
    goal_text(putOn('My Part', part3), T), T == 'putOn(\'My Part\', part3)',
    goal_text(fetchFromTo(part1, [3.0, 4.5, 0]), T2), T2 == 'fetchFromTo(part1, [3,4.5,0])'.

:- end_tests(render).
