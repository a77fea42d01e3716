/*  test_worldfile.pl -- world files: good ones load, bad ones are refused
    with file, line and column, every problem once, and the current world
    stays; a world of 10,000 parts loads in under 2 s.  */
:- use_module(util).
:- use_module('../../prolog/worldfile').
:- use_module('../../prolog/world').
:- use_module(library(process)).

bad(Name, File) :- atomic_list_concat(['tests/worlds/bad/', Name, '.pl'], Rel), repo_path(Rel, File).

errors_of(Name, Errs) :-
    bad(Name, F), worldfile_read(F, _, Errs0),
    repo_path('', R),
    maplist([E0, E]>>( atom_concat(R, E, E0) -> true ; E = E0 ), Errs0, Errs).

:- begin_tests(worldfile, [setup(reset_planner), cleanup(reset_planner)]).

test(appendix_worlds_load) :-
    forall(member(N, ['appendix_a.pl', 'appendix_f.pl']),
           ( atom_concat('tests/worlds/', N, Rel), repo_path(Rel, F),
             worldfile_read(F, _, Errs), Errs == [] )).
test(appendix_a_file_is_the_built_in_world) :-
    repo_path('tests/worlds/appendix_a.pl', F), worldfile_read(F, W, []),
    world:world_initial(W0), assertion(W == W0).
test(syntax_error_names_line_and_column) :-
    errors_of(syntax, E), assertion(E == ['tests/worlds/bad/syntax.pl:3:20: syntax error: operator_expected']).
test(unknown_fact) :-
    errors_of(unknown, E),
    assertion(E == ['tests/worlds/bad/unknown.pl:3:1: unknown fact colour(part1,red) (expected loc/3, feat/2, arm/2, holding/1 or attr/3)']).
test(two_parts_in_one_place) :-
    errors_of(overlap, E), assertion(E == ['tests/worlds/bad/overlap.pl:3:1: part1 and part2 are in one place (their volumes overlap)']).
test(floating_part) :-
    errors_of(floating, E), assertion(E == ['tests/worlds/bad/floating.pl:3:1: part2 floats in the air at [8,0,2]: nothing is under it']).
test(loc_without_feat) :-
    errors_of(nofeat, E), assertion(E == ['tests/worlds/bad/nofeat.pl:1:1: part1 has a loc/3 but no feat/2']).
test(missing_file) :-
    worldfile_read('/nonexistent/w.pl', _, E), assertion(E == ['/nonexistent/w.pl:0: no such file']).
test(refused_file_keeps_the_world, [setup(reset_planner)]) :-
    current_world(W0), bad(overlap, F),
    capture(\+ initialize(F), Out),
    current_world(W), assertion(W == W0),
    format(string(Exp), "Task failed: the world file ~w was refused; the world is unchanged.", [F]),
    assertion(Out == [Exp]).

%   Issue 13: two syntax errors in a row gave no message at all (and the
%   fact after the first error was skipped unread).
test(two_syntax_errors_in_a_row_are_both_reported) :-
    errors_of(syntax2, E),
    assertion(E == ['tests/worlds/bad/syntax2.pl:2:20: syntax error: operator_expected',
                    'tests/worlds/bad/syntax2.pl:3:19: syntax error: cannot_start_term']).
test(two_syntax_errors_refuse_the_file_with_a_message, [setup(reset_planner)]) :-
    bad(syntax2, F), current_world(W0),
    capture(\+ initialize(F), Out),
    current_world(W), assertion(W == W0),
    format(string(Exp), "Task failed: the world file ~w was refused; the world is unchanged.", [F]),
    assertion(Out == [Exp]).

%   A directory was reported as "no such file".
test(a_directory_is_a_directory) :-
    repo_path('tests/worlds', D),
    worldfile_read(D, _, E),
    format(atom(Exp), "~w:0: is a directory, not a world file", [D]),
    assertion(E == [Exp]).
test(a_fifo_is_not_a_regular_file) :-
    temp_dir(D), directory_file_path(D, 'w.pl', F),
    process_create(path(mkfifo), [F], []),
    worldfile_read(F, _, E),
    format(atom(Exp), "~w:0: is not a regular file (a device, FIFO or socket)", [F]),
    assertion(E == [Exp]).

%   NaN, infinities, 1e308, impossible poses, grips and orientations used
%   to load (and break `world` or the tasks later).
test(numbers_out_of_range_are_refused_where_they_are) :-
    errors_of(numbers, E),
    assertion(E == [ 'tests/worlds/bad/numbers.pl:2:1: loc of p1: [nan,0,0] is not a location: its coordinates must be finite numbers',
                     'tests/worlds/bad/numbers.pl:3:1: loc of p2: [1.0e+308,0,0] is outside the cell (|X| and |Y| at most 100 in, Z at most 100 in)',
                     'tests/worlds/bad/numbers.pl:3:37: feat of p2: [1,inf,1] are not features: dimensions must be finite numbers',
                     'tests/worlds/bad/numbers.pl:4:1: loc of p3: orientation [-100,0,1] is beyond the pitch range (+-90 degrees)',
                     'tests/worlds/bad/numbers.pl:4:37: feat/2 wants feat(Name, [L,W,H]) with positive numbers',
                     'tests/worlds/bad/numbers.pl:5:1: loc of p4: [7,0,-1] is below the table',
                     'tests/worlds/bad/numbers.pl:5:37: feat of p4: [1,1,0.001] are not features: dimensions are 0.01 to 100 in',
                     'tests/worlds/bad/numbers.pl:6:1: arm/2: the arm cannot be at [20,0,0] with [-90,0,3]: beyond reach' ]).
test(a_grip_beyond_3_in_is_refused) :-
    world_text("loc(p1, [5,5,0], [-90,0,3.5]). feat(p1, [1,1,1]).\narm([5,0,5], [-90,0,4]).\n", F),
    worldfile_read(F, _, E),
    format(atom(E1), "~w:1:1: loc of p1: orientation [-90,0,3.5] is beyond the gripper range (0 to 3 in)", [F]),
    format(atom(E2), "~w:2:1: arm/2: the arm cannot be at [5,0,5] with [-90,0,4]: beyond the gripper range (0 to 3 in)", [F]),
    assertion(E == [E1, E2]).

%   A part named nothing made fetch(nothing) succeed without moving.
test(keywords_and_bad_names_are_refused) :-
    errors_of(names, E),
    assertion(E == [ 'tests/worlds/bad/names.pl:2:1: nothing is a keyword of the planner (what an empty gripper holds), not a name for a part',
                     'tests/worlds/bad/names.pl:2:37: nothing is a keyword of the planner (what an empty gripper holds), not a name for a part',
                     'tests/worlds/bad/names.pl:3:1: the empty name cannot name a part',
                     'tests/worlds/bad/names.pl:4:1: none is a keyword of the planner (no part at all), not a name for a part',
                     'tests/worlds/bad/names.pl:5:1: attr of part1: f(A) is not an attribute value (an atom such as red or \'dark red\', or a number)',
                     'tests/worlds/bad/names.pl:6:1: attr of part1: the empty key' ]).
test(a_second_value_for_one_key_is_refused) :-
    errors_of(attrs, E),
    assertion(E == ['tests/worlds/bad/attrs.pl:5:1: a second attr colour for part1 (the first is on line 3)']).

%   Names with spaces, and attribute values with spaces, are kept whole.
test(names_and_values_with_spaces_load_whole, [setup(reset_planner)]) :-
    repo_path('tests/worlds/spaces.pl', F),
    worldfile_read(F, W, E), assertion(E == []),
    assertion(W = w([obj('My Part', [5,5,0], _, _, ['colour'-'dark red']),
                     obj(part2, [5,5,1], _, _, [colour-'light blue', weight-2.5])], _, nothing)),
    capture(initialize(F), _),
    attr('My Part', colour, C), assertion(C == 'dark red'),
    current_world(W1), assertion(world_rests_on(W1, part2, 'My Part')).

%   Loading 1,000 parts took 45 s (pairwise checks with nth1); 10,000 did
%   not finish.  CPU time, so that a busy machine does not fail it.
test(ten_thousand_parts_load_in_under_2_s) :-
    temp_dir(D), directory_file_path(D, 'grid.pl', F),
    write_grid_world(F, 10000),
    statistics(cputime, C0),
    worldfile_read(F, W, E),
    statistics(cputime, C1), T is C1 - C0,
    assertion(E == []),
    W = w(Os, _, _), length(Os, N), assertion(N == 10000),
    assertion(T < 2.0).

%   ... and finds the same problems with the same messages.
test(a_big_world_reports_its_one_overlap_and_one_floating_part) :-
    temp_dir(D), directory_file_path(D, 'grid.pl', F),
    write_grid_world(F, 10000),
    open(F, append, S),
    format(S, "loc(extra1, [-19.9,-20,0], [-90,0,0.5]). feat(extra1, [0.5,0.5,0.5]).~n", []),
    format(S, "loc(extra2, [60,60,3], [-90,0,0.5]). feat(extra2, [0.5,0.5,0.5]).~n", []),
    close(S),
    worldfile_read(F, _, E),
    format(atom(E1), "~w:10003:1: p1 and extra1 are in one place (their volumes overlap)", [F]),
    format(atom(E2), "~w:10004:1: extra2 floats in the air at [60,60,3]: nothing is under it", [F]),
    assertion(E == [E1, E2]).

test(a_file_over_the_size_limit_is_refused_unread,
     [setup(( worldfile:size_limit(Old), retractall(worldfile:size_limit(_)),
              assertz(worldfile:size_limit(100)) )),
      cleanup(( retractall(worldfile:size_limit(_)), assertz(worldfile:size_limit(Old)) ))]) :-
    repo_path('tests/worlds/appendix_f.pl', F),
    worldfile:worldfile_read(F, W, Errs),
    var(W),
    Errs = [E],
    once(sub_atom(E, _, _, _, 'is larger than 0 MiB, the limit for world files')).

:- end_tests(worldfile).

world_text(Text, F) :-
    temp_dir(D), directory_file_path(D, 'w.pl', F),
    open(F, write, S), format(S, "~w", [Text]), close(S).
