/*  test_pragma.pl -- Pragma's pure core: clauses/2, interpret/5, part_support/3.

    The inputs are the terms rvg's C side builds for these sentences (as
    `rvg --trace` prints them), so Pragma is tested here without the C
    side, against world terms made in the test: the same relations the
    planner uses (rotation included), the readings of PP chains, the
    questions back as outcomes, and names that stay atoms.
*/
:- use_module(library(plunit)).
:- use_module('../../prolog/pragma.pl').
:- use_module('../../prolog/world').
:- use_module('../../prolog/motion').
:- use_module('../../prolog/planner').

input_term(on_rotated,
    input("is part1 on part3?",[t(is,is,[q-(is)]),t(part1,part1,[]),t(on,on,[prep-on]),t(part3,part3,[]),t(?,?,[])],parse([frame(q,[w(is,is,'','QCOP',[q-(is)])]),frame(np,[w(part1,part1,'','NAME',[])]),frame(pp,[w(on,on,'','PREP',[prep-on])]),frame(np,[w(part3,part3,'','NAME',[])]),frame(end,[w(?,?,'','CLOSE',[])])]))).
input_term(where,
    input("where is part1?",[t(where,where,[q-where]),t(is,is,[q-(is)]),t(part1,part1,[]),t(?,?,[])],parse([frame(q,[w(where,where,'','WHAT',[q-where]),w(is,is,'','COP',[q-(is)])]),frame(np,[w(part1,part1,'','NAME',[])]),frame(end,[w(?,?,'','CLOSE',[])])]))).
input_term(dest_modifier,
    input("put part1 on the block on part3",[t(put,put,[task-put]),t(part1,part1,[]),t(on,on,[prep-on]),t(the,the,[det-the]),t(block,block,[kind-part]),t(on,on,[prep-on]),t(part3,part3,[]),t('.','.',[])],parse([frame(act,[w(put,put,'','VERB',[task-put])]),frame(np,[w(part1,part1,'','NAME',[])]),frame(pp,[w(on,on,'','PREP',[prep-on])]),frame(np,[w(the,the,'','DET',[det-the]),w(block,block,'','NOUN',[kind-part])]),frame(pp,[w(on,on,'','PREP',[prep-on])]),frame(np,[w(part3,part3,'','NAME',[])]),frame(end,[w('.','.','','CLOSE',[])])]))).
input_term(two_sentences,
    input("Pick up part2. Put it on part1.",[t(pick,pick,[task-fetch]),t(up,up,[prt-up]),t(part2,part2,[]),t('.','.',[]),t(put,put,[task-put]),t(it,it,[pron-it]),t(on,on,[prep-on]),t(part1,part1,[]),t('.','.',[])],parse([frame(act,[w(pick,pick,'','VERB',[task-fetch]),w(up,up,'','PRT',[prt-up])]),frame(np,[w(part2,part2,'','NAME',[])]),frame(end,[w('.','.','','CLOSE',[])]),frame(act,[w(put,put,'','VERB',[task-put])]),frame(np,[w(it,it,'','PRON',[pron-it])]),frame(pp,[w(on,on,'','PREP',[prep-on])]),frame(np,[w(part1,part1,'','NAME',[])]),frame(end,[w('.','.','','CLOSE',[])])]))).
input_term(which,
    input("pick up the cube",[t(pick,pick,[task-fetch]),t(up,up,[prt-up]),t(the,the,[det-the]),t(cube,cube,[kind-part,shape-cube]),t('.','.',[])],parse([frame(act,[w(pick,pick,'','VERB',[task-fetch]),w(up,up,'','PRT',[prt-up])]),frame(np,[w(the,the,'','DET',[det-the]),w(cube,cube,'','NOUN',[kind-part,shape-cube])]),frame(end,[w('.','.','','CLOSE',[])])]))).
input_term(quoted,
    input("insert a cube called \"a);x\" at 3 3 0",[t(insert,insert,[task-insert]),t(a,a,[det-a]),t(cube,cube,[kind-part,shape-cube]),t(called,called,[]),t('"a);x"','a);x',[]),t(at,at,[prep-at]),t('[3,3,0]','[3,3,0]',[]),t('.','.',[])],parse([frame(act,[w(insert,insert,'','VERB',[task-insert])]),frame(np,[w(a,a,'','DET',[det-a]),w(cube,cube,'','NOUN',[kind-part,shape-cube]),w(called,called,'','CALLED',[]),w('"a);x"','"a);x"','','NAME',[])]),frame(pp,[w(at,at,'','PREP',[prep-at])]),frame(loc,[w('[3,3,0]','[3,3,0]','','COORD',[])]),frame(end,[w('.','.','','CLOSE',[])])]))).
input_term(two_on_one,
    input("put part1 and part2 on part3",[t(put,put,[task-put]),t(part1,part1,[]),t(and,and,[conj-and]),t(part2,part2,[]),t(on,on,[prep-on]),t(part3,part3,[]),t('.','.',[])],parse([frame(act,[w(put,put,'','VERB',[task-put])]),frame(np,[w(part1,part1,'','NAME',[])]),frame(conj,[w(and,and,'','ANDNP',[conj-and])]),frame(np,[w(part2,part2,'','NAME',[])]),frame(pp,[w(on,on,'','PREP',[prep-on])]),frame(np,[w(part3,part3,'','NAME',[])]),frame(end,[w('.','.','','CLOSE',[])])]))).
input_term(gapping,
    input("put part1 on part2 and part5 on part6",[t(put,put,[task-put]),t(part1,part1,[]),t(on,on,[prep-on]),t(part2,part2,[]),t(and,and,[conj-and]),t(part5,part5,[]),t(on,on,[prep-on]),t(part6,part6,[]),t('.','.',[])],parse([frame(act,[w(put,put,'','VERB',[task-put])]),frame(np,[w(part1,part1,'','NAME',[])]),frame(pp,[w(on,on,'','PREP',[prep-on])]),frame(np,[w(part2,part2,'','NAME',[])]),frame(conj,[w(and,and,'','ANDNP',[conj-and])]),frame(np,[w(part5,part5,'','NAME',[])]),frame(pp,[w(on,on,'','PREP',[prep-on])]),frame(np,[w(part6,part6,'','NAME',[])]),frame(end,[w('.','.','','CLOSE',[])])]))).
input_term(draw_file,
    input("draw the world in Cell.svg",[t(draw,draw,[task-draw]),t(the,the,[det-the]),t(world,world,[kind-world]),t(in,in,[prep-in]),t('Cell.svg','Cell.svg',[kind-file]),t('.','.',[])],parse([frame(act,[w(draw,draw,'','VERB',[task-draw])]),frame(np,[w(the,the,'','DET',[det-the]),w(world,world,'','NOUN',[kind-world])]),frame(pp,[w(in,in,'','PREP',[prep-in])]),frame(np,[w('Cell.svg','Cell.svg','','NAME',[kind-file])]),frame(end,[w('.','.','','CLOSE',[])])]))).
input_term(picture_quoted,
    input("save a picture of the cell in 'my cell.svg'",[t(save,save,[task-save]),t(a,a,[det-a]),t(picture,picture,[kind-picture]),t(of,of,[prep-of]),t(the,the,[det-the]),t(cell,cell,[kind-world]),t(in,in,[prep-in]),t('\'my cell.svg\'','my cell.svg',[]),t('.','.',[])],parse([frame(act,[w(save,save,'','VERB',[task-save])]),frame(np,[w(a,a,'','DET',[det-a]),w(picture,picture,'','NOUN',[kind-picture])]),frame(pp,[w(of,of,'','PREP',[prep-of])]),frame(np,[w(the,the,'','DET',[det-the]),w(cell,cell,'','NOUN',[kind-world])]),frame(pp,[w(in,in,'','PREP',[prep-in])]),frame(np,[w('\'my cell.svg\'','\'my cell.svg\'','','NAME',[])]),frame(end,[w('.','.','','CLOSE',[])])]))).
input_term(put_in_file,
    input("put part1 in cell.svg",[t(put,put,[task-put]),t(part1,part1,[]),t(in,in,[prep-in]),t('cell.svg','cell.svg',[kind-file]),t('.','.',[])],parse([frame(act,[w(put,put,'','VERB',[task-put])]),frame(np,[w(part1,part1,'','NAME',[])]),frame(pp,[w(in,in,'','PREP',[prep-in])]),frame(np,[w('cell.svg','cell.svg','','NAME',[kind-file])]),frame(end,[w('.','.','','CLOSE',[])])]))).
input_term(moves_file,
    input("save the moves in moves.mic",[t(save,save,[task-save]),t(the,the,[det-the]),t(moves,move,[task-move]),t(in,in,[prep-in]),t('moves.mic','moves.mic',[kind-file]),t('.','.',[])],parse([frame(act,[w(save,save,'','VERB',[task-save])]),frame(np,[w(the,the,'','DET',[det-the]),w(moves,move,s,'NOUN',[kind-moves])]),frame(pp,[w(in,in,'','PREP',[prep-in])]),frame(np,[w('moves.mic','moves.mic','','NAME',[kind-file])]),frame(end,[w('.','.','','CLOSE',[])])]))).
input_term(draw_part,
    input("draw part1 in x.svg",[t(draw,draw,[task-draw]),t(part1,part1,[]),t(in,in,[prep-in]),t('x.svg','x.svg',[kind-file]),t('.','.',[])],parse([frame(act,[w(draw,draw,'','VERB',[task-draw])]),frame(np,[w(part1,part1,'','NAME',[])]),frame(pp,[w(in,in,'','PREP',[prep-in])]),frame(np,[w('x.svg','x.svg','','NAME',[kind-file])]),frame(end,[w('.','.','','CLOSE',[])])]))).

frames(Name, Frames) :- input_term(Name, input(_, _, parse(Frames))).

%   The one clause of Name, interpreted against W with an empty discourse.
outcome(Name, W, Out) :-
    frames(Name, Fs), clauses(Fs, [C]),
    interpret(C, W, d(none, []), _, Out).

rotated_world(w([ obj(part1, [8,1.5,1], [-90,0,1],   [1,1,1],       [colour-red, shape-cube, size-small]),
                  obj(part2, [5,-5,0],  [-90,0,1.5], [1.5,1.5,1.5], [colour-green, shape-cube, size-medium]),
                  obj(part3, [8,0,0],   [-90,90,2],  [4,2,1],       [colour-blue, shape-block, size-large]) ],
                arm([5,0,0], [-90,0,0]), nothing)).

%   part2 on part3, the others on the table.
stacked_world(W) :-
    world_initial(W0),
    world_update_object(W0, part2, [obj(N,_,O,F,A), obj(N,[8,0,1],O,F,A)]>>true, W).

:- begin_tests(pragma).

test(rotation_on) :-
    rotated_world(W),
    outcome(on_rotated, W, answer('Yes.')),
    part_support(W, part1, on(part3)).
test(rotation_unturned_is_in_the_air) :-
    rotated_world(W0),
    world_update_object(W0, part3, [obj(N,L,[P,_,G],F,A), obj(N,L,[P,0,G],F,A)]>>true, W),
    part_support(W, part1, air),
    outcome(on_rotated, W, answer('No, part1 is in the air.')).
test(where) :-
    world_initial(W),
    outcome(where, W, answer('part1 is at [5,5,0], on the table.')).
test(destination_with_modifier) :-
    stacked_world(W),
    outcome(dest_modifier, W, goals([putOn(part1, part2)])).
test(destination_modifier_not_denoting) :-
    world_initial(W),                    % nothing is on part3: "the block on part3" fails
    outcome(dest_modifier, W, Out),
    assertion(Out = error(_)).
test(two_sentences_two_clauses) :-
    frames(two_sentences, Fs), clauses(Fs, Cs), length(Cs, 2).
test(it_across_clauses) :-
    world_initial(W),
    frames(two_sentences, Fs), clauses(Fs, [C1, C2]),
    interpret(C1, W, d(none, []), D1, goals([fetch(part2)])),
    interpret(C2, W, D1, _, goals([putOn(part2, part1)])).
test(which_is_a_question_back) :-
    world_initial(W),
    outcome(which, W, ask(which(cube, [part1, part2]))).
test(which_after_the_answer) :-
    world_initial(W),
    frames(which, Fs), clauses(Fs, [C]),
    interpret(C, W, d(none, [part2]), d(part2, _), goals([fetch(part2)])).
test(quoted_name_is_an_atom) :-
    world_initial(W),
    outcome(quoted, W, goals([insert(Name, [3,3,0], [1.5,1.5,1.5])|_])),
    Name == 'a);x'.
test(two_on_one_refused) :-
    world_initial(W),
    outcome(two_on_one, W, error(T)),
    sub_atom(T, 0, _, _, 'Only one part fits on part3').
test(gapping) :-
    world_initial(W0),
    foldl([N, Wa, Wb]>>world_add_object(Wa, obj(N, [0,0,0], [-90,0,1], [1,1,1], []), Wb),
          [part5, part6], W0, W),
    outcome(gapping, W, goals([putOn(part1, part2), putOn(part5, part6)])).
%   Pictures (issue 10): the file name is an atom in the goal, as typed.
test(draw_the_world_in_a_file) :-
    world_initial(W), outcome(draw_file, W, Out),
    assertion(Out == goals([world(svg('Cell.svg'))])),
    goal_line(world(svg('Cell.svg')), T), assertion(T == 'world(svg(\'Cell.svg\'))').
test(a_picture_of_the_cell_in_a_quoted_file_name) :-
    world_initial(W), outcome(picture_quoted, W, Out),
    assertion(Out == goals([world(svg('my cell.svg'))])).
test(a_file_is_not_a_part) :-
    world_initial(W), outcome(put_in_file, W, Out),
    assertion(Out == error('I can only do that with a part, not the file.')).
test(save_the_moves_in_a_file) :-
    world_initial(W), outcome(moves_file, W, Out),
    assertion(Out == goals([saveMoves('moves.mic')])).
test(only_the_whole_cell_is_drawn) :-
    world_initial(W), outcome(draw_part, W, error(T)),
    assertion(sub_atom(T, 0, _, _, 'I can only draw the whole cell')).
test(goal_line) :-
    goal_line(fetchFromTo(part1, [6.1234567, 0, 0]), T1), T1 == 'fetchFromTo(part1,[6.1234567,0,0])',
    goal_line(putOn(part1, part2), T2), T2 == 'putOn(part1,part2)'.

%   Ctrl-C: the stop check fires before the fourth motion; the task stops
%   there, the arm is where the third motion left it, and nothing more
%   moves.
stop_after(N) :- nb_getval(motions_seen, K), K >= N.
count_motion(moved(_, To, _)) :- !, nb_getval(motions_seen, K), K1 is K + 1,
    nb_setval(motions_seen, K1), nb_setval(last_to, To).
count_motion(opened(_, To)) :- !, count_motion(moved(_, To, _)).
count_motion(gripped(_, To, _)) :- !, count_motion(moved(_, To, _)).
count_motion(_).

test(ctrl_c_stops_before_the_next_motion, [cleanup(stop_check_off)]) :-
    with_output_to(string(_), planner:initialize),
    nb_setval(motions_seen, 0),
    motion_add_listener(test_count, count_motion),
    motion_set_stop_check(stop_after(3)),
    with_output_to(string(_), ( planner:fetchFromTo(part1, [2,5,0]) -> R = done ; R = failed )),
    motion_remove_listener(test_count),
    R == failed,
    nb_getval(motions_seen, 3),
    planner:last_failure(Why), once(sub_atom(Why, _, _, _, 'Ctrl-C')),
    nb_getval(last_to, p(X,Y,Z,_,_,_)),
    planner:arm([X,Y,Z], _).

stop_check_off :- motion_set_stop_check(fail), motion_remove_listener(test_count).

test(reset_while_connected_keeps_the_real_arm, [cleanup(planner:set_setting(connected, no))]) :-
    with_output_to(string(_), planner:initialize),
    current_world(W0), world_set_arm(W0, [6,0,4], [-90,0,3], W1), set_world(W1),
    planner:set_setting(connected, yes),
    once(pragma:reset_world(W)),
    once(world_arm(W, [6,0,4], _)),
    once(world_object(W, part1, [5,5,0], _, _)).
test(reset_while_connected_and_holding_is_refused, [cleanup(planner:set_setting(connected, no))]) :-
    with_output_to(string(_), planner:initialize),
    current_world(W0), world_set_held(W0, part1, W1), set_world(W1),
    planner:set_setting(connected, yes),
    with_output_to(string(S), \+ pragma:reset_world(_)),
    once(sub_string(S, _, _, _, "holding part1")).

:- end_tests(pragma).
