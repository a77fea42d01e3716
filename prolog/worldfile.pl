/*  worldfile.pl -- world files: a cell described in the planner's own terms.

    A world file is a file of Prolog facts:

        loc(Obj, [X,Y,Z], [Pitch,Roll,Grip]).   where Obj stands
        feat(Obj, [L,W,H]).                      its dimensions (inches)
        arm([X,Y,Z], [Pitch,Roll,Grip]).         the arm (default: home)
        holding(Obj).  or  holding(nothing).     the gripper's contents
        attr(Obj, Key, Value).                   e.g. attr(part1, colour, red)

    It is read whole and checked before anything changes: a syntax error,
    an unknown fact, a part with a loc but no feat (or the reverse), two
    parts sharing space, a part floating in the air or a held part away
    from the gripper is reported as FILE:LINE: message, and the load fails.
*/

:- module(worldfile,
          [ worldfile_load/2,             % +File, -World
            worldfile_read/3              % +File, -World, -Errors
          ]).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(world).

%!  worldfile_load(+File, -W) is semidet.
%
%   Prints every problem found (to user_error) and fails if there is one.
worldfile_load(File, W) :-
    worldfile_read(File, W, Errs),
    (   Errs == []
    ->  true
    ;   forall(member(E, Errs), format(user_error, "~w~n", [E])),
        fail
    ).

%!  worldfile_read(+File, -W, -Errors) is det.
%
%   Errors is a list of "FILE:LINE: message" atoms, [] when W is good.
worldfile_read(File, W, Errors) :-
    (   exists_file(File)
    ->  catch(setup_call_cleanup(open(File, read, S),
                                 read_facts(S, File, Facts, Errs0),
                                 close(S)),
              E, ( message_to_text(E, T), Facts = [], Errs0 = [File:0-T] ))
    ;   Facts = [], Errs0 = [File:0-'no such file']
    ),
    (   Errs0 == []
    ->  build(File, Facts, W, Errs)
    ;   Errs = Errs0
    ),
    maplist([F:L-M, T]>>format(atom(T), "~w:~w: ~w", [F, L, M]), Errs, Errors).

message_to_text(E, T) :-
    (   E = error(Formal, _) -> format(atom(T), "~q", [Formal]) ; format(atom(T), "~q", [E]) ).

read_facts(S, File, Facts, Errs) :-
    catch(read_term(S, T, [term_position(P), syntax_errors(error)]), E, true),
    (   nonvar(E)
    ->  syntax_error_text(E, File, Err),
        Errs = [Err|Errs1], Facts = Facts1,
        skip_to_next(S),
        read_facts(S, File, Facts1, Errs1)
    ;   T == end_of_file
    ->  Facts = [], Errs = []
    ;   stream_position_data(line_count, P, Line),
        (   fact_ok(T, Msg)
        ->  (   Msg == ok
            ->  Facts = [Line-T|Facts1], Errs = Errs1
            ;   Facts = Facts1, Errs = [File:Line-Msg|Errs1]
            )
        ;   format(atom(M), "unknown fact ~q (expected loc/3, feat/2, arm/2, holding/1 or attr/3)", [T]),
            Facts = Facts1, Errs = [File:Line-M|Errs1]
        ),
        read_facts(S, File, Facts1, Errs1)
    ).

syntax_error_text(error(syntax_error(What), Ctx), File, File:Where-M) :- !,
    (   Ctx = stream(_, Line, LinePos, _) -> Col is LinePos + 1, format(atom(Where), "~w:~w", [Line, Col])
    ;   Ctx = file(_, Line, LinePos, _) -> Col is LinePos + 1, format(atom(Where), "~w:~w", [Line, Col])
    ;   Where = '?'
    ),
    format(atom(M), "syntax error: ~w", [What]).
syntax_error_text(E, File, File:'?'-M) :-
    message_to_text(E, M).

skip_to_next(S) :-
    catch(read_term(S, _, [syntax_errors(quiet)]), _, true).

numbers(L, N) :- is_list(L), length(L, N), maplist(number, L).

fact_ok(loc(O, L, Ori), M) :-
    (   atom(O), numbers(L, 3), numbers(Ori, 3) -> M = ok
    ;   M = 'loc/3 wants loc(Name, [X,Y,Z], [Pitch,Roll,Grip]) with numbers'
    ).
fact_ok(feat(O, F), M) :-
    (   atom(O), numbers(F, 3), maplist(<(0), F) -> M = ok
    ;   M = 'feat/2 wants feat(Name, [L,W,H]) with positive numbers'
    ).
fact_ok(arm(L, Ori), M) :-
    (   numbers(L, 3), numbers(Ori, 3) -> M = ok
    ;   M = 'arm/2 wants arm([X,Y,Z], [Pitch,Roll,Grip]) with numbers'
    ).
fact_ok(holding(O), M) :-
    (   atom(O) -> M = ok ; M = 'holding/1 wants an object name or nothing' ).
fact_ok(attr(O, K, _), M) :-
    (   atom(O), atom(K) -> M = ok ; M = 'attr/3 wants attr(Name, Key, Value)' ).

build(File, Facts, W, Errs) :-
    findall(L-O, member(L-loc(O,_,_), Facts), Locs),
    findall(L-O, member(L-feat(O,_), Facts), Feats),
    dup_errors(File, Locs, loc, E1),
    dup_errors(File, Feats, feat, E2),
    findall(File:L-M, ( member(L-O, Locs), \+ member(_-O, Feats),
                        format(atom(M), "~w has a loc/3 but no feat/2", [O]) ), E3),
    findall(File:L-M, ( member(L-O, Feats), \+ member(_-O, Locs),
                        format(atom(M), "~w has a feat/2 but no loc/3", [O]) ), E4),
    findall(L, member(L-arm(_,_), Facts), Arms),
    (   Arms = [_,L2|_] -> format(atom(M5), "a second arm/2 (the first is enough)", []), E5 = [File:L2-M5] ; E5 = [] ),
    findall(L-H, member(L-holding(H), Facts), Hs),
    (   Hs = [_,L3-_|_] -> E6 = [File:L3-'a second holding/1'] ; E6 = [] ),
    append([E1,E2,E3,E4,E5,E6], Errs0),
    (   Errs0 \== []
    ->  Errs = Errs0
    ;   findall(obj(O, Loc, Ori, F, As),
                ( member(_-loc(O, Loc, Ori), Facts), member(_-feat(O, F), Facts),
                  findall(K-V, member(_-attr(O, K, V), Facts), As) ),
                Objs),
        (   member(_-arm(AL, AO), Facts) -> true ; AL = [5,0,0], AO = [-90,0,0] ),
        (   member(LH-holding(H), Facts), H \== nothing -> true ; H = nothing, LH = 0 ),
        W = w(Objs, arm(AL, AO), H),
        physics_errors(File, Facts, W, LH, Errs)
    ).

dup_errors(File, Pairs, What, Errs) :-
    findall(File:L2-M,
            ( nth1(I, Pairs, _-O), nth1(J, Pairs, L2-O), J > I,
              format(atom(M), "a second ~w for ~w", [What, O]) ),
            Errs).

physics_errors(File, Facts, W, LH, Errs) :-
    world_held(W, H),
    (   H \== nothing, \+ world_object(W, H, _, _, _)
    ->  format(atom(M0), "holding(~w), but there is no such object", [H]), E0 = [File:LH-M0]
    ;   H \== nothing, world_object(W, H, L, _, _), world_arm(W, AL, _), \+ same_point(L, AL)
    ->  format(atom(M0), "holding(~w), but ~w is not at the arm's point", [H, H]), E0 = [File:LH-M0]
    ;   E0 = []
    ),
    world_objects(W, Ns),
    findall(File:Line-M,
            ( nth1(I, Ns, A), nth1(J, Ns, B), J > I,
              world_object_box(W, A, BA), world_object_box(W, B, BB),
              boxes_overlap(BA, BB),
              member(Line-loc(B,_,_), Facts),
              format(atom(M), "~w and ~w are in one place (their volumes overlap)", [A, B]) ),
            E1),
    findall(File:Line-M,
            ( member(O, Ns), O \== H,
              world_object(W, O, [X,Y,Z], _, _),
              \+ same_number(Z, 0),
              \+ ( world_rests_on(W, O, _) ),
              member(Line-loc(O,_,_), Facts),
              format(atom(M), "~w floats in the air at ~w: nothing is under it", [O, [X,Y,Z]]) ),
            E2),
    findall(File:Line-M,
            ( member(Line-attr(O,_,_), Facts), \+ memberchk(O, Ns),
              format(atom(M), "attr/3 for ~w, which has no loc/3", [O]) ),
            E3),
    append([E0, E1, E2, E3], Errs).
