/*  memory.pl -- event memory: what the arm did, why, and the world then.

    A listener on the motion interface (motion.pl) that records every user
    request as a goal tree, the way SHRDLU's planner kept its history:

        request          one English clause that asked for planner goals
                         (Pragma's request_started/request_ended events:
                         the sentence as typed, the clause's text, its
                         goals), or one task typed at the planner's own
                         toplevel (then the request is the task alone)
          task           a user task (task_started .. task_done/task_failed):
                         stack(A,B,C,L), putOn(A,B), fetchFromTo(A,L) ...
            subtask      subtask_started(Kind) .. subtask_ended(Kind, _):
                         fetchFromTo(A,Dest), putOn(A,B), fetch(O),
                         placeAt(L), clear_top(O), store(Held, For),
                         clear_spot(L, H), restore(H, L), approach(L),
                         depart, mate(A,B), twist(X), fasten(A,B),
                         rotate(D)
              motion     moved/3, opened/2, gripped/3, rotated/4 (leaves)

    Every node has a number (its identity), its parent, its kind, and its
    place in time: the sequence numbers of the events that began and ended
    it (every event the memory hears gets the next number).  The world
    before and after a node is the world at those two events.  Worlds are
    stored compactly: every change the current world (world_store.pl)
    reports (an object moved, the arm, the gripper), under the number of
    the event it comes before, and now and then the whole world (when a
    request begins and 16 have begun since the last, or when the world is
    replaced); a world is rebuilt on demand from the last whole one before
    it.  So recording costs the same per motion, and almost the same per
    request, whatever the number of parts.

    Nothing is recorded in rehearsal (motion_rehearse/1 silences every
    listener), so the memory holds what was really done.  A subtask that
    made no motion and has no recorded subtask (fetching a part already
    held, clearing a top that was clear, a depart already at the safe
    height) is not kept.  Loading a world (initialize/1) and connecting
    the arm (connected/1) are not requests.  Attribute tasks (set_attr/3, clear_attr/2, which
    "insert a red cube" uses to colour the new part) are not requests of
    their own: they are kept as tasks of the request that ran them.

    The memory is bounded: it keeps the last memory_limit/1 requests
    (default 50; memory_set_limit/1 changes it), the oldest dropped whole
    when a new one begins.  Measured in the three-part cell (docs/rvg.md,
    "What the system remembers"): a one-motion request keeps about 4.5 KB,
    a stack of three parts (40 motions, 52 nodes) about 35 KB, so 50
    stacks about 1.9 MB; 10,000 requests keep the last 50 and no more
    (tests/prolog/test_memory.pl).

    The API below is what Pragma's English answers are built on; it is
    also usable from the planner's toplevel (?- memory_requests(Rs)).
*/

:- module(memory,
          [ memory_listener/1,            % +Event
            memory_reset/0,
            memory_limit/1,               % -N
            memory_set_limit/1,           % +N
            memory_requests/1,            % -RequestIds (oldest first)
            memory_node/2,                % ?Id, ?Kind
            memory_parent/2,              % +Id, -ParentId
            memory_children/2,            % +Id, -Ids (in time order)
            memory_descendant/2,          % +Id, ?Descendant
            memory_ancestor/2,            % +Id, ?Ancestor
            memory_request_of/2,          % +Id, -RequestId
            memory_span/3,                % +Id, -Start, -End
            memory_status/2,              % +Id, -done/failed
            memory_nodes/1,               % -Ids, every node in time order
            memory_world_before/2,        % +Id, -World
            memory_world_after/2,         % +Id, -World
            memory_touched/2,             % +Id, -Parts
            memory_stats/1                % -Stats
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled, for this file (issue 11)
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(error)).
:- use_module(motion).
:- use_module(world_store).

:- dynamic
    node_/6,            % node_(Id, Parent, Request, Kind, Start, End); Parent none for a request
    status_/3,          % status_(Id, Request, failed): only failed nodes are listed
    base_/2,            % base_(Request, Seq): Request began at event Seq
    snap_/3,            % snap_(Epoch, Seq, Ref): the whole world at event Seq, recorded
                        % (recordz/3 copies a world of 160 parts in a quarter of assertz's time)
    delta_/3,           % delta_(Epoch, Seq, Change): a change after Epoch's whole world,
                        % heard before event Seq (in the order heard)
    request_order_/1,   % request_order_(Id), oldest first
    limit_/1.           % the number of requests kept

/* Open nodes are kept in a global variable, not the database: a list of
   open(Id, Kind, Start, Implicit, Child) with the innermost first.
   Implicit is true for the request made for a task typed at the planner's
   toplevel.  Child becomes true (nb_setarg/3, in the stored list itself)
   when a child of the node is kept, which decides whether a subtask is
   kept; it used to be a fact asserted and retracted per node. */

%!  memory_reset is det.  Forgets everything.
memory_reset :-
    retractall(node_(_,_,_,_,_,_)), retractall(status_(_,_,_)),
    retractall(base_(_, _)), forall(retract(snap_(_, _, Ref)), erase(Ref)),
    retractall(delta_(_,_,_)), flag(memory_epoch, _, 0), flag(memory_since_snap, _, 0),
    retractall(request_order_(_)),
    nb_setval(memory_open, []),
    flag(memory_seq, _, 0),
    nb_setval(memory_count, 0).

%!  memory_limit(-N) is det.  How many requests are kept.
memory_limit(N) :- ( limit_(N0) -> N = N0 ; N = 50 ).

%!  memory_set_limit(+N) is det.  Keep the last N >= 1 requests.
memory_set_limit(N) :-
    must_be(positive_integer, N),
    retractall(limit_(_)), assertz(limit_(N)),
    trim.

state(K, V) :- ( nb_current(K, V0) -> V = V0 ; memory_reset, nb_getval(K, V) ).

next_seq(S) :- flag(memory_seq, S0, S0 + 1), S is S0 + 1.
next_id(Id) :- flag(memory_id, Id0, Id0 + 1), Id is Id0 + 1.

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The listener
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  memory_listener(+Event) is det.
%
%   Registered as motion listener `memory` when this module loads.  Events
%   it does not use (say/2, summary/2, comment/3) cost a clause lookup.
memory_listener(E) :-
    (   relevant(E) -> record(E) ; true ).

relevant(request_started(_, _, _)).
relevant(request_ended(_)).
relevant(task_started(_)).
relevant(task_done(_)).
relevant(task_failed(_, _)).
relevant(subtask_started(_)).
relevant(subtask_ended(_, _)).
relevant(moved(_, _, _)).
relevant(opened(_, _)).
relevant(gripped(_, _, _)).
relevant(rotated(_, _, _, _)).

record(E) :-
    next_seq(S),
    state(memory_open, Open0),
    (   E = request_started(_, _, _), Open0 = [_|_]
    ->  close_all(Open0, S), Open1 = []           % a request left open: close it
    ;   Open1 = Open0
    ),
    event(E, S, Open1, Open),
    ( Open == Open0 -> true ; nb_setval(memory_open, Open) ).

%!  memory_world_change(+Change) is det.
%
%   world_store.pl's listener: a change to the current world (not in a
%   rehearsal, whose world is put back), kept under the number the next
%   event will get and its own order, so the world when event S is heard
%   is the last whole world before it with every later change kept under
%   S or before.  A world replaced whole is kept as a whole world.
memory_world_change(C) :-
    (   motion_rehearsing -> true
    ;   flag(memory_epoch, E, E),
        (   E =:= 0 -> true                         % nothing to apply it to yet
        ;   flag(memory_seq, S0, S0), S is S0 + 1,
            (   C = world(W) -> whole_world(S, W) ; assertz(delta_(E, S, C)) )
        )
    ).

open_request(Open, R) :- last(Open, open(R, _, _, _, _)).

event(request_started(Text, Clause, Goals), S, [], [open(R, request(Text, Clause, Goals), S, false, false)]) :- !,
    begin_request(R, S).
event(request_ended(_), S, Open, []) :- !,
    close_all(Open, S).
event(task_started(G), _, [], []) :- not_a_request(G), !.
event(task_started(G), S, Open0, [open(T, task(G), S, false, false)|Open]) :- !,
    (   Open0 == []
    ->  begin_request(R, S),
        Open = [open(R, request(none, none, [G]), S, true, false)]
    ;   Open = Open0
    ),
    next_id(T).
event(task_done(_), S, Open0, Open) :- !, end_task(done, S, Open0, Open).
event(task_failed(_, _), S, Open0, Open) :- !, end_task(failed, S, Open0, Open).
event(subtask_started(K), S, Open, [open(Id, K, S, false, false)|Open]) :- !,
    Open = [_|_], next_id(Id).
event(subtask_ended(K, St), S, Open0, Open) :- !,
    (   append(Inner, [E|Open], Open0), E = open(_, K1, _, _, _), K1 =@= K
    ->  close_inner(Inner, [E|Open], S),
        close_node(E, Open, S, St)
    ;   Open = Open0
    ).
event(Motion, S, Open, Open) :-
    (   Open = [open(P, _, _, _, _)|_]
    ->  open_request(Open, R), next_id(Id),
        assertz(node_(Id, P, R, motion(Motion), S, S)), note_child(Open)
    ;   true
    ).

%   Loading a world and connecting the arm are not things the arm did.
not_a_request(initialize(_)).
not_a_request(connected(_)).

begin_request(R, S) :-
    next_id(R),
    flag(memory_since_snap, N0, N0 + 1),
    whole_world_every(K), flag(memory_epoch, E, E),
    (   ( N0 >= K ; E =:= 0 ) -> world_store_world(W), whole_world(S, W) ; true ),
    assertz(base_(R, S)),
    assertz(request_order_(R)),
    state(memory_count, C0), C is C0 + 1, nb_setval(memory_count, C),
    trim.

end_task(St, S, Open0, Open) :-
    (   append(Inner, [E|Open1], Open0), E = open(_, task(_), _, _, _)
    ->  close_inner(Inner, [E|Open1], S),
        close_node(E, Open1, S, St),
        (   Open1 = [open(_, request(_, _, _), _, true, _)] -> close_all(Open1, S), Open = []
        ;   Open = Open1
        )
    ;   Open = Open0
    ).

%   Nodes that began inside one that ends and were not ended (cannot
%   happen with planner.pl's subtask/2; kept safe): ended with it.
close_inner([], _, _).
close_inner([O|Os], Below, S) :-
    append(Os, Below, Below1), close_node(O, Below1, S, failed), close_inner(Os, Below, S).

close_all([], _).
close_all([O|Os], S) :- close_node(O, Os, S, done), close_all(Os, S).

%   close_node(+Open, +OpenBelowIt, +Seq, +Status)
close_node(open(Id, Kind, S0, _, Child), Below, S, St) :-
    (   Below = [open(P, _, _, _, _)|_] -> true ; P = none ),
    (   Below == [] -> R = Id ; open_request(Below, R) ),
    (   ( Child == true ; Kind = task(_) )    % a subtask only with something under it
    ->  assertz(node_(Id, P, R, Kind, S0, S)), note_child(Below),
        ( St == done -> true ; assertz(status_(Id, R, St)) )
    ;   Kind = request(_, _, _)
    ->  drop_request(Id)
    ;   true
    ).

%   The innermost open node (the head of the stored list) has a kept child.
note_child([open(_, _, _, _, C)|_]) :- C == true, !.
note_child([O|_]) :- !, nb_setarg(5, O, true).
note_child([]).

%   The number of requests kept is counted in memory_count, so keeping
%   the bound costs nothing while under it.
trim :-
    memory_limit(N),
    state(memory_count, C),
    (   C > N, request_order_(R) -> drop_request(R), trim ; true ).

drop_request(R) :-
    (   retract(request_order_(R))
    ->  state(memory_count, C0), C is C0 - 1, nb_setval(memory_count, C)
    ;   true
    ),
    retractall(status_(_, R, _)),
    retractall(node_(_, _, R, _, _, _)),
    retractall(base_(R, _)),
    prune.

%   A request that finds this many begun since the last whole world keeps
%   a new one: a past world is rebuilt from at most this many requests'
%   changes, and a request copies the cell only this seldom.
whole_world_every(16).

%   W is the whole world as of event S: a new epoch begins.
whole_world(S, W) :-
    recordz(memory_world, W, Ref),
    flag(memory_epoch, E0, E0 + 1), E is E0 + 1,
    assertz(snap_(E, S, Ref)),
    flag(memory_since_snap, _, 0).

%   Epochs no request kept needs: all before the last whole world at or
%   before the oldest request's start (one retractall an epoch).
prune :-
    (   request_order_(R1), base_(R1, S0) -> true ; S0 = inf ),
    findall(E-Ref, ( snap_(E, Sq, Ref), ( S0 == inf -> true ; Sq =< S0 ) ), ERs),
    (   ERs = [_, _|_]
    ->  max_member(Keep-_, ERs),
        forall(( member(E-Ref, ERs), E < Keep ),
               ( retract(snap_(E, _, _)), erase(Ref), retractall(delta_(E, _, _)) ))
    ;   true
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Worlds: a request's first world and the changes after it
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   A change (world_store.pl's words) applied to a world term.
apply_change(at(N,L,O), w(Os0, A, H), w(Os, A, H)) :- !,
    (   append(B, [obj(N,_,_,F,As)|Rest], Os0)
    ->  append(B, [obj(N,L,O,F,As)|Rest], Os)
    ;   Os = Os0
    ).
apply_change(obj(N,L,O,F,As), w(Os0, A, H), w(Os, A, H)) :- !,
    (   append(B, [obj(N,_,_,_,_)|Rest], Os0)
    ->  append(B, [obj(N,L,O,F,As)|Rest], Os)
    ;   append(Os0, [obj(N,L,O,F,As)], Os)
    ).
apply_change(gone(N), w(Os0, A, H), w(Os, A, H)) :- !,
    (   selectchk(obj(N,_,_,_,_), Os0, Os1) -> Os = Os1 ; Os = Os0 ).
apply_change(renamed(N0, N), w(Os0, A, H), w(Os, A, H)) :- !,
    (   append(B, [obj(N0,L,O,F,As)|Rest], Os0)
    ->  append(B, [obj(N,L,O,F,As)|Rest], Os)
    ;   Os = Os0
    ).
apply_change(arm(A), w(Os, _, H), w(Os, A, H)) :- !.
apply_change(held(H), w(Os, A, _), w(Os, A, H)) :- !.
apply_change(world(W), _, W).

%   The world when event S was heard: the last whole world then, and the
%   changes after it.
world_at(_, S, W) :-
    findall(E-Ref, ( snap_(E, Sq, Ref), Sq =< S ), ERs),
    max_member(E-Ref, ERs),
    recorded(memory_world, W0, Ref),
    findall(C, ( delta_(E, S1, C), S1 =< S ), Cs),
    foldl(apply_change, Cs, W0, W).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Queries
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  memory_requests(-Ids) is det.  The requests remembered, oldest first.
memory_requests(Rs) :- findall(R, ( request_order_(R), node_(R, none, _, _, _, _) ), Rs).

%!  memory_node(?Id, ?Kind) is nondet.
%
%   Kind is request(Sentence, ClauseText, Goals) (Sentence `none` for a
%   task typed at the planner's toplevel), task(Goal), a subtask kind
%   (see the module header) or motion(Event).
memory_node(Id, Kind) :- node_(Id, _, _, Kind, _, _).

%!  memory_parent(+Id, -Parent) is semidet.  Fails for a request.
memory_parent(Id, P) :- must_be(integer, Id), node_(Id, P, _, _, _, _), P \== none.

%!  memory_children(+Id, -Ids) is det.  In the order they began.
memory_children(Id, Cs) :-
    must_be(integer, Id),
    findall(S-C, node_(C, Id, _, _, S, _), Ps), keysort(Ps, Ps1), pairs_values_(Ps1, Cs).

pairs_values_([], []).
pairs_values_([_-V|Ps], [V|Vs]) :- pairs_values_(Ps, Vs).

%!  memory_descendant(+Id, ?D) is nondet.  D is under Id (not Id itself).
memory_descendant(Id, D) :- node_(C, Id, _, _, _, _), ( D = C ; memory_descendant(C, D) ).

%!  memory_ancestor(+Id, ?A) is nondet.  The parent first, the request last.
memory_ancestor(Id, A) :- memory_parent(Id, P), ( A = P ; memory_ancestor(P, A) ).

%!  memory_request_of(+Id, -R) is det.
memory_request_of(Id, R) :- must_be(integer, Id), node_(Id, _, R, _, _, _).

%!  memory_span(+Id, -Start, -End) is det.  Sequence numbers of the events
%   that began and ended the node (equal for a motion).
memory_span(Id, S, E) :- must_be(integer, Id), node_(Id, _, _, _, S, E).

%!  memory_status(+Id, -Status) is det.  done, or failed (the task or
%   subtask failed; what it did before is kept).
memory_status(Id, St) :- ( status_(Id, _, St0) -> St = St0 ; St = done ).

%!  memory_nodes(-Ids) is det.  Every node remembered, in the order they began.
memory_nodes(Ids) :-
    findall(S-Id, node_(Id, _, _, _, S, _), Ps), keysort(Ps, Ps1), pairs_values_(Ps1, Ids).

%!  memory_world_before(+Id, -W) is det.  The world (world.pl term) when
%   the node began; for a motion, just before it.
memory_world_before(Id, W) :-
    must_be(integer, Id),
    node_(Id, _, R, K, S, _),
    ( K = motion(_) -> S1 is S - 1 ; S1 = S ),
    world_at(R, S1, W).

%!  memory_world_after(+Id, -W) is det.  The world when the node ended;
%   for a motion, when the next event was heard (a part let go of has
%   come to rest by then).
memory_world_after(Id, W) :-
    must_be(integer, Id),
    node_(Id, _, R, K, _, E),
    ( K = motion(_) -> E1 is E + 1 ; E1 = E ),
    world_at(R, E1, W).

%!  memory_touched(+Id, -Parts) is det.
%
%   The parts the node touched: every part the gripper held during one of
%   its motions or picked up in one of its fetches, in the order first
%   touched.
memory_touched(Id, Ps) :-
    must_be(integer, Id),
    findall(S-P, ( ( D = Id ; memory_descendant(Id, D) ), touched_by(D, S, P) ), SPs),
    keysort(SPs, SPs1), pairs_values_(SPs1, Ps0),
    list_to_set(Ps0, Ps).

touched_by(D, S, P) :- node_(D, _, _, fetch(P), S, _).
touched_by(D, S, P) :- node_(D, _, _, motion(moved(_, _, P)), S, _), P \== nothing.
touched_by(D, S, P) :- node_(D, _, _, motion(rotated(_, P, _, _)), S, _), P \== nothing.

%!  memory_stats(-Stats) is det.
%
%   requests(N), nodes(N), deltas(N), limit(N): what is kept now.
memory_stats([requests(R), nodes(N), deltas(D), limit(L)]) :-
    aggregate_all(count, request_order_(_), R),
    aggregate_all(count, node_(_,_,_,_,_,_), N),
    aggregate_all(count, delta_(_,_,_), D),
    memory_limit(L).

:- initialization(memory_reset).
:- motion_add_listener(memory, memory:memory_listener).
:- world_store_listen(memory:memory_world_change).
