/*  world_store.pl -- the current world, kept as indexed facts.

    world.pl defines the world as one pure term, w(Objects, Arm, Held), and
    every rule of the cell is a relation over such a term.  The planner
    needs one *current* world, changed after every motion.  Kept as one
    term in the database, each motion copied the whole world several times
    and every question scanned every part, so the cost of a motion grew
    with the number of parts (N^1.8 to N^2.4; issue 11).

    Here the current world is facts: one per object (keyed by its name,
    with its place in the listing order), the arm, the gripper, and a grid
    of 2-inch cells naming the objects whose footprint meets each cell
    (but the held part, which moves with every motion and is in every
    local world).  A
    motion changes the arm, and the held part with it, in constant time.
    A question about one place (where a released part comes to rest, what
    the gripper closes on, what a part would hit there) is asked of the
    *local world*: a world.pl term holding the objects from the cells
    around that place, in the world's own order, so that world.pl's pure
    relations answer it exactly as they would on the whole world (an
    object that meets no cell of the region cannot share area with it).
    The objects are also filed by the height of their top, for the highest
    top in the cell (the planner's travelling height).

    world_store_world/1 builds the whole term (for Pragma, the web view,
    the event memory's first world of a request, and tests), and
    world_store_set/1 replaces everything.  A listener (the event memory)
    hears every change as data: at(Name, Loc, Ori) (moved or turned),
    obj(Name, Loc, Ori, Feat, Attrs) (new or otherwise changed),
    gone(Name), renamed(Old, New), arm(Arm), held(Held), world(W).
*/

:- module(world_store,
          [ world_store_world/1,          % -W
            world_store_set/1,            % +W
            world_store_object/5,         % ?Name, ?Loc, ?Ori, ?Feat, ?Attrs
            world_store_arm/1,            % -Arm: arm(Loc, Ori) or arm(unknown)
            world_store_held/1,           % -Held
            world_store_set_arm/2,        % +Loc, +Ori
            world_store_set_arm_unknown/0,
            world_store_set_held/1,       % +Held
            world_store_update/2,         % +Name, :Update
            world_store_put/1,            % +Obj
            world_store_add/1,            % +Obj
            world_store_remove/1,         % +Name
            world_store_near/3,           % +Names, +Regions, -W
            world_store_max_top/2,        % +Exclude, -Top
            world_store_listen/1          % :Goal
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled, for this file (issue 11)
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(pairs)).
:- use_module(world).

:- meta_predicate world_store_update(+, 2), world_store_listen(1).

:- dynamic
    obj_/6,         % obj_(Name, Seq, Loc, Ori, Feat, Attrs); Seq orders the listing
    cells_/2,       % cells_(Name, Keys): the grid cells its footprint meets
    cell_/3,        % cell_(Key, Seq, Name): Name (listed Seq-th) meets the cell
    big_/1,         % big_(Name): meets too many cells to list; always near
    arm_/1,         % arm(Loc, Ori) or arm(unknown)
    held_/1,        % the held object's name, or nothing
    band_/3,        % band_(floor(Top), Name, Top), for the highest top
    band_count_/2,  % band_count_(Band, N): N > 0 objects in the band
    max_top_/2,     % max_top_(Exclude, Top), kept until a filed top changes
    listener_/1.    % call(G, Change) hears every change

cell_size(2.0).
cell_margin(0.01).      % a footprint's cells reach this far past its edges
max_cells(256).         % more than this and an object (or a region) is big

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The whole world
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  world_store_world(-W) is det.  The current world as one world.pl term.
world_store_world(w(Os, Arm, H)) :-
    findall(S-obj(N,L,O,F,A), obj_(N, S, L, O, F, A), Ps),
    keysort(Ps, Ps1),
    pairs_values(Ps1, Os),
    arm_(Arm), held_(H).

%!  world_store_set(+W) is det.
%
%   W becomes the current world.  When W has the objects the store has, in
%   the same order (Pragma putting back the world after a rehearsal), only
%   what differs is changed; else everything is replaced.
world_store_set(W) :-
    W = w(Os, Arm, H),
    findall(S-N, obj_(N, S, _, _, _, _), SNs),
    keysort(SNs, SNs1),
    pairs_values(SNs1, Ns0),
    world_objects(W, Ns),
    (   Ns == Ns0
    ->  maplist(world_store_put, Os),
        world_store_set_held(H),
        (   arm_(Arm) -> true
        ;   retractall(arm_(_)), assertz(arm_(Arm)), changed(arm(Arm))
        )
    ;   replace(W)
    ).

replace(w(Os, Arm, H)) :-
    clear,
    flag(world_store_seq, _, 0),
    assertz(arm_(Arm)), assertz(held_(H)),
    maplist(add_obj, Os),
    changed(world(w(Os, Arm, H))).

clear :-
    retractall(obj_(_,_,_,_,_,_)), retractall(cells_(_,_)), retractall(cell_(_,_,_)),
    retractall(big_(_)), retractall(arm_(_)), retractall(held_(_)),
    retractall(band_(_,_,_)), retractall(band_count_(_,_)), retractall(max_top_(_,_)).

add_obj(obj(N, L, O, F, A)) :-
    flag(world_store_seq, S0, S0 + 1), S is S0 + 1,
    assertz(obj_(N, S, L, O, F, A)),
    (   held_(N) -> true ; register(N, S, L, O, F) ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Looking up
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  world_store_object(?Name, ?Loc, ?Ori, ?Feat, ?Attrs) is nondet.
%   Det (first-argument indexed) with Name given; in the world's order
%   without.
world_store_object(N, L, O, F, A) :-
    (   atom(N)
    ->  obj_(N, _, L, O, F, A)
    ;   world_store_world(w(Os, _, _)), member(obj(N, L, O, F, A), Os)
    ).

%!  world_store_arm(-Arm) is det.
world_store_arm(A) :- arm_(A).

%!  world_store_held(-H) is det.
world_store_held(H) :- held_(H).

%!  world_store_near(+Names, +Regions, -W) is det.
%
%   The local world: the arm, the gripper and, in the world's order, the
%   objects named, the held one, and every object whose footprint meets a
%   grid cell of a region.  A region is a box(X0,X1,Y0,Y1,Z0,Z1) (only its
%   footprint counts) or a point [X,Y|_].  world.pl's relations give the
%   same answers on it as on the whole world for any question about those
%   objects and places.
world_store_near(Names, Regions, w(Os, Arm, H)) :-
    held_(H), arm_(Arm),
    (   regions_names(Regions, SNs0, SNs1)
    ->  findall(S-N, ( ( member(N, [H|Names]) ; big_(N) ), obj_(N, S, _, _, _, _) ), SNs1),
        sort(SNs0, SNs),                        % the world's order, each once
        near_objects(SNs, Os)
    ;   world_store_world(w(Os, _, _))         % a region too big to list
    ).

near_objects([], []).
near_objects([S-N|SNs], [obj(N,L,O,F,A)|Os]) :-
    obj_(N, S, L, O, F, A), !,
    near_objects(SNs, Os).

%   Seq-Name of the objects filed in the cells the regions meet, as a
%   difference list; fails when a region meets too many cells.
regions_names([], Ns, Ns).
regions_names([R|Rs], Ns0, Ns) :-
    region_range(R, IX0, IX1, IY0, IY1),
    findall(S-N, ( between(IX0, IX1, IX), between(IY0, IY1, IY),
                   K is IX * 1000003 + IY, cell_(K, S, N) ), Ns0, Ns1),
    regions_names(Rs, Ns1, Ns).

region_range(box(X0,X1,Y0,Y1,_,_), IX0, IX1, IY0, IY1) :- !,
    cell_range(X0, X1, Y0, Y1, IX0, IX1, IY0, IY1).
region_range([X,Y|_], IX0, IX1, IY0, IY1) :-
    cell_range(X, X, Y, Y, IX0, IX1, IY0, IY1).

cell_range(X0, X1, Y0, Y1, IX0, IX1, IY0, IY1) :-
    cell_size(C), cell_margin(M), max_cells(Max),
    IX0 is floor((X0 - M) / C), IX1 is floor((X1 + M) / C),
    IY0 is floor((Y0 - M) / C), IY1 is floor((Y1 + M) / C),
    (IX1 - IX0 + 1) * (IY1 - IY0 + 1) =< Max.

%   The keys of the cells a footprint meets; fails when there are too many.
box_keys(box(X0,X1,Y0,Y1,_,_), Keys) :-
    cell_range(X0, X1, Y0, Y1, IX0, IX1, IY0, IY1),
    findall(K, ( between(IX0, IX1, IX), between(IY0, IY1, IY), K is IX * 1000003 + IY ), Keys).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Changing
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  world_store_set_arm(+Loc, +Ori) is det.
%
%   Moves the arm; a held object keeps its bottom centre at the tool point
%   (world_set_arm/4).
world_store_set_arm(L, O) :-
    retractall(arm_(_)), assertz(arm_(arm(L, O))),
    changed(arm(arm(L, O))),
    held_(H),
    (   H \== nothing, obj_(H, _, L0, _, _, _), L0 \== L
    ->  world_store_update(H, set_loc(L))
    ;   true
    ).

set_loc(L, obj(N,_,O,F,A), obj(N,L,O,F,A)).

%!  world_store_set_arm_unknown is det.  After a fault: where is unknown.
world_store_set_arm_unknown :-
    retractall(arm_(_)), assertz(arm_(arm(unknown))),
    changed(arm(arm(unknown))).

%!  world_store_set_held(+H) is det.
world_store_set_held(H) :-
    held_(H0),
    (   H0 == H -> true
    ;   retractall(held_(_)), assertz(held_(H)),
        unregister(H),
        (   obj_(H0, S, L, O, F, _) -> register(H0, S, L, O, F) ; true ),
        changed(held(H))
    ).

%!  world_store_update(+Name, :Update) is semidet.
%
%   call(Update, Obj0, Obj) gives the object's new state; it keeps its
%   place in the listing order (and may take a new name).  Fails when
%   there is no object Name.
world_store_update(N, G) :-
    obj_(N, S, L0, O0, F0, A0),
    call(G, obj(N, L0, O0, F0, A0), obj(N1, L, O, F, A)),
    retract(obj_(N, S, _, _, _, _)),
    assertz(obj_(N1, S, L, O, F, A)),
    (   N1 == N, F == F0, O == O0, L == L0 -> true
    ;   held_(N) -> true                    % the held part is in no cell
    ;   unregister(N), register(N1, S, L, O, F)
    ),
    (   N1 \== N -> changed(renamed(N, N1)) ; true ),
    (   F == F0, A == A0 -> changed(at(N1, L, O)) ; changed(obj(N1, L, O, F, A)) ).

%!  world_store_put(+Obj) is semidet.
%
%   Obj, obj(Name, Loc, Ori, Feat, Attrs), is what the object of its name
%   is now (nothing changes when it already is); fails when there is none.
world_store_put(obj(N, L, O, F, A)) :-
    (   obj_(N, _, L0, O0, F0, A0), L0-O0-F0-A0 == L-O-F-A
    ->  true
    ;   world_store_update(N, becomes(obj(N, L, O, F, A)))
    ).

becomes(New, _, New).

%!  world_store_add(+Obj) is det.  A new object, last in the listing.
world_store_add(obj(N, L, O, F, A)) :-
    add_obj(obj(N, L, O, F, A)),
    changed(obj(N, L, O, F, A)).

%!  world_store_remove(+Name) is det.
world_store_remove(N) :-
    (   retract(obj_(N, _, _, _, _, _))
    ->  unregister(N), changed(gone(N))
    ;   true
    ).

register(N, S, L, O, F) :-
    box_at(F, O, L, Box),
    file_top(N, Box),
    (   box_keys(Box, Keys)
    ->  assertz(cells_(N, Keys)),
        forall(member(K, Keys), assertz(cell_(K, S, N)))
    ;   assertz(big_(N))
    ).

unregister(N) :-
    unfile_top(N),
    (   retract(cells_(N, Keys))
    ->  forall(member(K, Keys), retract(cell_(K, _, N)))
    ;   retractall(big_(N))
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The highest top (world_max_top/3, indexed)

   Every object but the held one is filed under the band of its top
   (floor(Top), in inches), and each band keeps its count.  The highest
   top is in the highest band that holds an object other than Exclude, so
   finding it looks at the few bands there are and the objects of one; it
   is kept until a filed top changes (a part let go of, or gripped).
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  world_store_max_top(+Exclude, -Top) is det.
%
%   The highest top of the objects other than Exclude, 0 for none; the
%   held part is always excluded (world_max_top/3 is only ever asked
%   without it).
world_store_max_top(Ex, Top) :-
    (   max_top_(Ex, T0)
    ->  Top = T0
    ;   highest_top(Ex, Top),
        assertz(max_top_(Ex, Top))
    ).

highest_top(Ex, Top) :-
    findall(B, band_count_(B, _), Bs0),
    sort(0, @>=, Bs0, Bs),
    (   member(B, Bs),
        findall(T, ( band_(B, N, T), N \== Ex ), [T0|Ts])   % not aggregate_all: library(aggregate)
    ->  max_list([0, T0|Ts], Top)                         % would load from source at the first motion
    ;   Top = 0
    ).

file_top(N, Box) :-
    retractall(max_top_(_, _)),
    Box = box(_,_,_,_,_,T),
    B is floor(T),
    assertz(band_(B, N, T)),
    (   retract(band_count_(B, C0)) -> C is C0 + 1 ; C = 1 ),
    assertz(band_count_(B, C)).

unfile_top(N) :-
    (   retract(band_(B, N, _))
    ->  retractall(max_top_(_, _)),
        retract(band_count_(B, C0)),
        (   C0 > 1 -> C is C0 - 1, assertz(band_count_(B, C)) ; true )
    ;   true
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The listener
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  world_store_listen(:Goal) is det.  call(Goal, Change) for every change
%   from now on (one listener; a new one replaces it).
world_store_listen(G) :-
    retractall(listener_(_)), assertz(listener_(G)).

changed(C) :-
    (   listener_(G) -> call(G, C) ; true ).

:- initialization(( arm_(_) -> true ; world_initial(W), world_store_set(W) )).
