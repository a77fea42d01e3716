/*  fault_checks.pl -- the fault matrix, for test_fault_matrix.sh.

    The planner, connected(yes) to one tmsim, makes one moveArm per row of
    the table below while tmsim injects the row's fault into that move
    (tmsim --fault-file: a new ID arms a fault for the next motion
    command).  After every row:

      - the task ended as the row expects (done, or failed), and the
        planner's message names the fault;
      - the planner's world model holds the arm where tmsim's registers
        say it is (tmsim --state, which tmsim writes before every reply:
        the registers, not what the host believes); for a row that loses
        the position, the model says "unknown", and after connected(yes)
        it holds the registers again;
      - the move's @STEP reached the arm once (tmsim --log): never resent.

    Arguments after --: the port, the fault file, the state file, the log.
    Prints "ok - ..." / "not ok - ..." per check and one "matrix|..." line
    per row for the table the shell prints.
*/
:- use_module('../../prolog/planner').
:- use_module(library(readutil)).
:- use_module(library(lists)).

%   row(Name, Fault, Expect, Fragment)
%   Expect: done | failed | lost; Fragment: the words the message must hold.
row('silent arm',         'silent 2',  lost,   "lost contact with the arm: timeout (no reply to @STEP within").
row('lost reply',         'mute',      failed, "but the move was not confirmed: timeout (no reply to @STEP within").
row('garbage',            'garbage',   failed, "but the move was not confirmed: garbled reply (\"\\x7f?E\" in reply to @STEP)").
row('partial reply',      'partial',   failed, "garbled reply (partial reply \"1\" to @STEP, no CR within").
row('split bytes',        'split 15',  done,   "").
%   A second reply is worded the same whether it was waiting before the
%   check's @READ or reached a busy host in front of that @READ's reply.
row('duplicated reply',   'duplicate', failed, "but the move was not confirmed: duplicated reply (2 replies to one @STEP)").
row('early done',         'early',     failed, "but the move was not confirmed: duplicated reply (2 replies to one @STEP)").
%   Line noise is named with the same words however it reaches the host:
%   with the move's reply, or (noise next) glued in front of the reply to
%   the @READ that checks it, as a host that read late used to see it.
row('line noise',         'noise',     failed, "but the move was not confirmed: line noise (3 stray bytes \"\\x15\\xfe\\x80\" after the reply to @STEP)").
row('line noise, late',   'noise next', failed, "but the move was not confirmed: line noise (3 stray bytes \"\\x15\\xfe\\x80\" after the reply to @STEP)").
row('line noise, before', 'noise before', failed, "but the move was not confirmed: line noise (3 stray bytes \"\\x15\\xfe\\x80\" before the reply to @STEP)").
row('STOP key',           'stop',      failed, "] before reaching [6,0,3]: STOP key (the move was aborted on the pendant)").
row('joint limit',        'limit',     failed, "] before reaching [6,0,3]: joint limit (the controller cut the move short)").
row('limit, no motion',   'limit 0',   failed, "the arm did not move from [").
row('limit, no motion',   'limit 0',   failed, "toward [6,0,3]: joint limit (the controller refused the move)").
row('controller restart', 'restart',   lost,   "the arm's position is unknown: controller restart (the registers read back as zero").
row('line closed',        'hangup',    lost,   "lost contact with the arm: line closed (").

said(Row, Fmt, Args, Goal) :-
    format(atom(What), Fmt, Args),
    format(atom(Name), "~w: ~w", [Row, What]),
    check(Name, Goal).

check(Name, Goal) :-
    (   catch(Goal, E, (print_message(error, E), fail))
    ->  format("ok - ~w~n", [Name])
    ;   format("not ok - ~w~n", [Name])
    ),
    flush_output.

args(Port, Fault, State, Log) :-
    current_prolog_flag(argv, [Port, Fault, State, Log|_]).

%   The registers tmsim holds, from its --state file.
tmsim_registers(State, Regs) :-
    read_file_to_string(State, S, []),
    split_string(S, " \n", " \n", Parts0),
    exclude(==(""), Parts0, Parts),
    maplist(number_string, Regs, Parts),
    length(Regs, 6).

%   The world model's arm is where the registers are (within the one
%   half-step the read-back point is rounded to, docs/calc.md).
model_is_arm(State) :-
    planner:arm_point(P),
    robot:robot_ik(P, K),
    tmsim_registers(State, R),
    maplist([A,B]>>(abs(A-B) =< 1), K, R).

steps_in_log(Log, N) :-
    read_file_to_string(Log, S, []),
    split_string(S, "\n", "", Lines),
    aggregate_all(count, ( member(L, Lines), sub_string(L, _, _, _, " @STEP ") ), N).

%   Alternate between two points, so that every row's move is a real one.
target([6,3,3]) :- planner:arm_point(p(X,Y,Z,_,_,_)), abs(X-6) < 1.0e-6, abs(Y) < 1.0e-6, abs(Z-3) < 1.0e-6, !.
target([6,0,3]).

run_rows :-
    args(Port, Fault, State, Log),
    check('connected(yes) on tmsim', ( robotPort(Port), speed(15), connected(yes) )),
    check('the model starts where the arm is', model_is_arm(State)),
    capture(moveArm([6,0,3]), _),                 % a known starting point
    findall(r(N, F, E, W), row(N, F, E, W), Rows0),
    merge_rows(Rows0, Rows),
    foldl(run_row(Port, Fault, State, Log), Rows, 1, _),
    holding_across_a_restart(Fault).

%   The model holds a part; the controller restarts (its gripper reads
%   back 0): after connected(yes) the model no longer holds it, and says so.
holding_across_a_restart(Fault) :-
    capture(insert(pr, [6,-3,0], [1,1,1]), _),
    capture(fetch(pr), _),
    check('restart while holding: the model holds pr first', planner:holding(pr)),
    setup_call_cleanup(open(Fault, write, Out), write(Out, "99 restart\n"), close(Out)),
    capture(moveArm([6,-3,3]), _),
    capture(connected(yes), Said),
    check('restart while holding: after connected(yes) the model holds nothing', planner:holding(nothing)),
    check('restart while holding: the planner says it no longer holds pr',
          sub_string(Said, _, _, _, "I no longer hold pr")).

%   A row may be written twice, once per fragment its message must hold.
merge_rows([], []).
merge_rows([r(N, F, E, W1), r(N, F, E, W2)|Rs], [r(N, F, E, [W1, W2])|Ms]) :- !,
    merge_rows(Rs, Ms).
merge_rows([r(N, F, E, W)|Rs], [r(N, F, E, [W])|Ms]) :-
    merge_rows(Rs, Ms).

capture(G, Out) :-
    with_output_to(string(Out), ( G -> true ; true )).

run_row(_Port, Fault, State, Log, r(Name, Spec, Expect, Words), I, I1) :-
    I1 is I + 1,
    target(To),
    steps_in_log(Log, S0),
    format(atom(Line), "~w ~w~n", [I, Spec]),
    setup_call_cleanup(open(Fault, write, Out), write(Out, Line), close(Out)),
    with_output_to(string(Said), ( moveArm(To) -> Result = done ; Result = failed )),
    split_string(Said, "\n", " ", Ls), exclude(==(""), Ls, Ls1),
    (   Ls1 == [] -> Msg = "" ; last(Ls1, Msg) ),
    steps_in_log(Log, S1),
    (   Expect == lost -> Want = failed ; Want = Expect ),
    (   Want == done -> Verb = succeeds ; Verb = fails ),
    said(Name, "the task ~w", [Verb], Result == Want),
    forall(( member(W, Words), W \== "" ),
           said(Name, "the message says \"~w\"", [W], sub_string(Said, _, _, _, W))),
    said(Name, "one @STEP reached the arm, none resent", [], S1 =:= S0 + 1),
    (   Expect == lost
    ->  said(Name, "the model says the arm's position is unknown", [],
             \+ catch(planner:arm_point(_), _, fail)),
        capture(connected(yes), _),
        said(Name, "after connected(yes) the model is where the arm is", [], model_is_arm(State))
    ;   said(Name, "the model is where the arm is (tmsim's registers)", [], model_is_arm(State))
    ),
    (   Msg == "" -> Shown = "(done)" ; Shown = Msg ),
    format("matrix|~w|~w|~w~n", [Name, Spec, Shown]),
    flush_output.
