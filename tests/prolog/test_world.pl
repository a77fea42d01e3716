:- use_module('../../prolog/world').
:- use_module(library(random)).
:- use_module(library(ordsets)).
:- begin_tests(world).

f_world(W) :-
    W = w([ obj(part1, [3,3,0], [-90,0,1],   [1,1,1],       []),
            obj(part2, [3,3,2], [-90,0,1.5], [1.5,1.5,1.5], []),
            obj(part3, [3,3,1], [-90,0,2],   [4,2,1],       []) ],
          arm([3,3,5], [-90,0,3]), nothing).

test(point_occupant_is_the_thesis_collision) :-
    world_initial(W),
    findall(O, world_point_occupant(W, [8,0,0], nothing, O), Os), Os == [part3].
test(point_occupant_excludes_held) :-
    world_initial(W),
    \+ world_point_occupant(W, [8,0,0], part3, _).
test(passive_landing_climbs_the_pile, [nondet]) :-
    f_world(W),
    world_landing(W, [3,3,0], nothing, L), L = [3,3,Z], Z =:= 3.5.
test(passive_landing_excludes_the_moved_object) :-
    f_world(W),
    world_landing(W, [3,3,1], part2, L), L = [3,3,Z], Z =:= 2.
test(mid_air_point_falls_to_the_table) :-
    world_initial(W),
    world_landing(W, [2,5,3], nothing, L), L = [2,5,Z], Z =:= 0.
test(rests_on, [nondet]) :-
    f_world(W),
    world_rests_on(W, part2, part3), world_rests_on(W, part3, part1),
    \+ world_rests_on(W, part1, _).
test(on_top_of) :-
    f_world(W), world_on_top_of(W, part3, Tops), Tops == [part2].
test(nearby_reproduces_appendix_f, [nondet]) :-
    W = w([ obj(part1, [2,5,1.5], [-90,0,1],   [1,1,1],       []),
            obj(part2, [2,5,0],   [-90,0,1.5], [1.5,1.5,1.5], []) ],
          arm([2,5,5], [-90,0,3]), nothing),
    nearby_spot(W, part2, part1, S), S == [3.75, 4.25, 0].
test(nearby_mirrors_below_the_x_axis, [nondet]) :-
    W = w([ obj(a, [2,-5,0], [-90,0,1], [2,2,1], []),
            obj(b, [2,-5,1], [-90,0,1], [1,1,1], []) ],
          arm([2,5,5], [-90,0,3]), nothing),
    nearby_spot(W, a, b, [X,Y,0]), X =:= 4.0, Y =:= -4.0.
test(melt_grows_as_appendix_a) :-
    W0 = w([ obj(part1, [8,0,0], [-90,0,1], [1,1,1], []),
             obj(part2, [8,0,1], [-90,0,1.5], [1.5,1.5,1.5], []) ],
           arm([8,0,1], [-90,90,1.5]), part2),
    world_melt(W0, part2, part1, W),
    world_objects(W, [part1]),
    world_object(W, part1, [8,0,0], [-90,0,1], F), F == [1.5,1.5,2.5].
test(held_object_follows_the_arm, [nondet]) :-
    world_initial(W0), world_set_held(W0, part1, W1),
    world_set_arm(W1, [6,6,5], [-90,0,1], W),
    world_object(W, part1, [6,6,5], _, _).
test(overlap_is_positive_volume_only) :-
    box_at([1,1,1], [-90,0,1], [0,0,0], A),
    box_at([1,1,1], [-90,0,1], [1,0,0], B),
    box_at([1,1,1], [-90,0,1], [0.9,0,0], C),
    \+ boxes_overlap(A, B), boxes_overlap(A, C).
test(quarter_roll_swaps_length_and_width) :-
    box_at([4,2,1], [-90,90,2], [0,0,0], box(X0,X1,Y0,Y1,_,_)),
    X1 - X0 =:= 2, Y1 - Y0 =:= 4.
test(offenders_count_a_second_support) :-
    W = w([ obj(a, [0,0,0], [-90,0,1], [1,1,1], []),
            obj(b, [1.2,0,0], [-90,0,1], [1,1,1], []) ],
          arm([5,0,5], [-90,0,3]), nothing),
    box_at([2,1,1], [-90,0,1], [0.6,0,1], Box),
    world_box_offenders(W, Box, c, Os), Os == [b].
test(the_thesis_nearby_spot_overlaps_part3) :-
    box_at([1,1,1], [-90,0,1], [3.75,4.25,0], A),
    box_at([4,2,1], [-90,0,2], [3,3,0], B),
    boxes_overlap(A, B).

%   Appendix F's cell when part1 goes NearBy: part3 at [3,3,0], part2
%   (with part1 on it) at the collide stack.
nearby_world(W) :-
    W = w([ obj(part1, [2,5,1.5], [-90,0,1],   [1,1,1],       []),
            obj(part2, [2,5,0],   [-90,0,1.5], [1.5,1.5,1.5], []),
            obj(part3, [3,3,0],   [-90,0,2],   [4,2,1],       []) ],
          arm([2,5,1.5], [-90,0,1]), part1).

test(an_object_lowered_from_above_rests_on_what_its_footprint_meets, [nondet]) :-
    %   The point [3.75,4.25] is off part3, but part1's footprint is not.
    nearby_world(W),
    world_landing(W, [3.75,4.25,0], part1, L), L = [X,Y,Z],
    assertion(( X =:= 3.75, Y =:= 4.25, Z =:= 1 )),
    world_object(W, part1, _, Ori, F), box_at(F, Ori, L, Box),
    assertion(\+ ( world_object_box(W, O, B), O \== part1, boxes_overlap(Box, B) )).
test(an_empty_gripper_lands_by_the_point) :-
    nearby_world(W),
    world_landing(W, [3.75,4.25,0], nothing, L), L = [_,_,Z], Z =:= 0.
test(a_released_object_falls_to_the_highest_top_its_footprint_meets) :-
    W = w([ obj(low,  [0,0,0],   [-90,0,1], [1,1,0.5], []),
            obj(high, [1.2,0,0], [-90,0,1], [1,1,1],   []),
            obj(m,    [0.3,0,3], [-90,0,1], [1,1,1],   []) ],
          arm([0.3,0,3], [-90,0,1]), m),
    world_rest_level(W, m, Z), Z =:= 1.
test(column_offenders_are_inside_or_over_the_box) :-
    W = w([ obj(in,   [0,0,0],   [-90,0,1], [1,1,1], []),
            obj(over, [3,0,2],   [-90,0,1], [1,1,1], []),
            obj(leg,  [3.6,0,0], [-90,0,1], [0.5,1,2], []),
            obj(side, [0,3,0],   [-90,0,1], [1,1,1], []) ],
          arm([5,0,5], [-90,0,3]), nothing),
    box_at([4,1,1], [-90,0,1], [1.5,0,0], Box),
    world_column_offenders(W, Box, x, Os),
    assertion(Os == [in, over, leg]).
test(centre_support) :-
    nearby_world(W0),
    world_update_object(W0, part1, [obj(N,_,O,F,A), obj(N,[3.75,4.25,1],O,F,A)]>>true, W1),
    world_set_held(W1, nothing, W),
    assertion(world_rests_on(W, part1, part3)),
    assertion(\+ world_centre_supported(W, part1)),
    assertion(\+ world_problem(W, _)),
    f_world(FW), assertion(world_centre_supported(FW, part2)).
test(world_problems_are_the_world_file_rules) :-
    world_initial(W0),
    assertion(\+ world_problem(W0, _)),
    world_update_object(W0, part1, [obj(N,_,O,F,A), obj(N,[8,0,0.5],O,F,A)]>>true, W1),
    assertion(world_problem(W1, overlap(part1, part3))),
    world_update_object(W0, part1, [obj(N,_,O,F,A), obj(N,[5,5,2],O,F,A)]>>true, W2),
    assertion(world_problem(W2, floats(part1))),
    world_set_held(W0, part1, W3),
    assertion(world_problem(W3, held_away(part1))).

%   The grid of boxes_contact_pairs/2 finds every pair the pairwise check
%   finds: 300 seeded sets of boxes of mixed sizes (0.01 to 40 in), many
%   touching exactly (on a 0.25 in lattice) or resting on each other.
test(contact_pairs_are_the_pairwise_ones) :-
    forall(between(1, 300, Seed),
           ( set_random(seed(Seed)),
             random_between(2, 40, N),
             numlist(1, N, Is),
             maplist(random_box, Is, IBs),
             boxes_contact_pairs(IBs, Pairs),
             findall(I-J, ( member(I-A, IBs), member(J-B, IBs), I < J, near(A, B) ), Want),
             findall(I-J, ( member(I-A, IBs), member(J-B, IBs), I < J, touching(A, B) ), Must),
             assertion(ord_subset(Must, Pairs)),
             assertion(ord_subset(Pairs, Want)) )).

random_box(I, I-box(X0,X1,Y0,Y1,Z0,Z1)) :-
    random_member(Sz, [0.01, 0.25, 0.5, 1, 1, 2, 5, 40]),
    random_between(0, 40, XI), random_between(0, 40, YI), random_between(0, 12, ZI),
    X0 is XI*0.25, Y0 is YI*0.25, Z0 is ZI*0.25,
    random_member(DX, [1, 1, 0.5, 2]), random_member(DZ, [1, 0.5]),
    X1 is X0 + Sz*DX, Y1 is Y0 + Sz, Z1 is Z0 + Sz*DZ.

%   Closed boxes meet (volume, a face, an edge or a corner in common).
touching(box(A0,A1,B0,B1,C0,C1), box(D0,D1,E0,E1,F0,F1)) :-
    max(A0,D0) =< min(A1,D1), max(B0,E0) =< min(B1,E1), max(C0,F0) =< min(C1,F1).
%   Within the 2e-5 in the grid may add.
near(box(A0,A1,B0,B1,C0,C1), box(D0,D1,E0,E1,F0,F1)) :-
    G = 2.1e-5,
    max(A0,D0) =< min(A1,D1) + G, max(B0,E0) =< min(B1,E1) + G, max(C0,F0) =< min(C1,F1) + G.

:- end_tests(world).
