/*  test_golden.pl -- the planner against Appendices A, B, C and F.  */
:- use_module(util).
:- use_module(library(readutil)).
:- use_module(library(process)).
:- begin_tests(golden, [setup(reset_planner), cleanup(reset_planner)]).

%   Appendix A, exactly as a user runs it: the planner from the shell, in
%   batch, start-up banner to exitsys.
test(appendix_a_batch) :-
    run_planner("assemble(part1, part2, [8.0,0.0,0.0]), world, exitsys", "", Out),
    golden_lines('appendix_a.out', Gold),
    assertion(Out == Gold).

%   Appendix B: the same task with the motion trace and MOVES.MIC.
test(appendix_b_trace, [setup(reset_planner)]) :-
    in_temp_dir(( capture(traceMoves(yes), _),
                  capture(( initialize, saveMoves(yes),
                            assemble(part1, part2, [8.0,0.0,0.0]), world ), Out),
                  read_file_to_string('MOVES.MIC', Mic, []) )),
    golden_lines('appendix_b.out', Gold),
    assertion(Out == Gold),
    nb_setval(appendix_c_text, Mic).

%   Appendix C: MOVES.MIC byte for byte, but for the date on line 12.
test(appendix_c_moves_mic, [setup(reset_planner)]) :-
    in_temp_dir(( capture(( traceMoves(yes), saveMoves(yes),
                            assemble(part1, part2, [8.0,0.0,0.0]) ), _),
                  read_file_to_string('MOVES.MIC', Mic, []) )),
    repo_path('tests/golden/appendix_c.mic', GF),
    read_file_to_string(GF, Gold, []),
    split_string(Mic, "\n", "", ML), split_string(Gold, "\n", "", GL),
    length(ML, N), length(GL, N),
    nth1(12, ML, DateLine),
    assertion(re_match("^File opened on: [A-Z][a-z]{2} [A-Z][a-z]{2} [ 123][0-9] [0-2][0-9]:[0-5][0-9]:[0-5][0-9] [0-9]{4}$", DateLine)),
    nth1(12, ML, _, MRest), nth1(12, GL, _, GRest),
    assertion(MRest == GRest).

test(appendix_c_without_trace_is_the_same_file, [setup(reset_planner)]) :-
    in_temp_dir(( capture(( saveMoves(yes), assemble(part1, part2, [8.0,0.0,0.0]) ), Out),
                  read_file_to_string('MOVES.MIC', Mic, []) )),
    repo_path('tests/golden/appendix_c.mic', GF), read_file_to_string(GF, Gold, []),
    split_string(Mic, "\n", "", ML), split_string(Gold, "\n", "", GL),
    nth1(12, ML, _, MRest), nth1(12, GL, _, GRest),
    assertion(MRest == GRest),
    assertion(memberchk("Assembly Task: Completed.", Out)).

%   The whole chain of the thesis: the planner's MOVES.MIC, compiled by
%   micc, gives Appendix E's opcodes word for word.
test(appendix_c_compiles_to_appendix_e, [setup(reset_planner)]) :-
    in_temp_dir(( capture(( saveMoves(yes), assemble(part1, part2, [8.0,0.0,0.0]) ), _),
                  repo_path('micc/micc', Micc),
                  process_create(Micc, ['-l', 'MOVES.lst', '-o', 'MOVES.opc', 'MOVES.MIC'],
                                 [stdout(null), stderr(null), process(P)]),
                  process_wait(P, Status),
                  read_file_to_string('MOVES.opc', Opc, []) )),
    assertion(Status == exit(0)),
    repo_path('tests/golden/appendix_e.opc', GF), read_file_to_string(GF, Gold, []),
    assertion(Opc == Gold).

%   Appendix F: the stack task, answering y, from Appendix F's world.
test(appendix_f_stack, [setup(reset_planner), nondet]) :-
    repo_path('tests/worlds/appendix_f.pl', WF),
    capture(initialize(WF), _),
    autoAnswer(yes),
    capture(( world, stack(part1, part2, part3, [3.0,3.0,0.0]), world ), Out),
    golden_lines('appendix_f.out', Gold0),
    append(Gold, ["Exiting to the operating system."], Gold0),
    assertion(Out == Gold).

%   The same, typed: answers read from standard input in a real process.
%   initialize/1 lists the loaded world; the transcript starts after it.
test(appendix_f_answers_from_stdin) :-
    repo_path('tests/worlds/appendix_f.pl', WF),
    format(string(G), "initialize('~w'), world, stack(part1, part2, part3, [3.0,3.0,0.0]), world, exitsys", [WF]),
    run_planner(G, "y\ny\n", Out0),
    once(( append(_, [L|Rest], Out0), sub_string(L, 0, _, _, "World loaded from") )),
    length(Listing, 8), append(Listing, Out, Rest),
    golden_lines('appendix_f.out', Gold),
    assertion(Out == Gold).

:- end_tests(golden).
