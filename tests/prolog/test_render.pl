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

:- end_tests(render).
