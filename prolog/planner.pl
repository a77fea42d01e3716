/*  planner.pl -- the MIC Planner: the rule base of thesis §3.2 and Table 3-1.

    Users type the thesis's predicates at the Prolog toplevel; the RVG
    shell calls the same predicates through the C interface.  Tasks are
    decomposed as the thesis describes (§3.2.4, §3.2.5):

        stack/assemble -> fetchFromTo/putOn/mate/fasten
        fetchFromTo    -> fetch + placeAt
        fetch          -> (clear top) (clear gripper) approach + grip
        placeAt        -> approach + unGrip + depart
        approach       -> depart, move above, (resolve a collision), move to
        depart/moveArm/grip/unGrip/rotateGripper  -> one motion each

    Conflicts are handled as §3.2.4 and Appendix F tell it: under the
    "assembly flag" motionCommand(assemble, First, Second) the object First
    must occupy its destination, so whatever is found there is cleared to
    the collide stack after the gripper's object is stored on the clear
    stack; otherwise an object is placed passively on top of what it finds.
    The tops of objects to be fetched are cleared after asking the user.
    No task leaves the cell in a state a world file could not describe
    (world_problem/2): spots the planner chooses are checked, objects
    come down from above onto what they find, and nothing is lifted from
    under another object (docs/planner.md, "Never an unsafe world").

    Every motion goes through motion.pl (one interface, with the actuator
    and the listeners); the rule base makes no I/O decision itself.  The
    current world (world_store.pl) changes after every motion, so a task
    that fails midway leaves the world as the arm really left it.  A motion
    changes only the arm and the held part there, and a question about one
    place is asked of the local world around it (world_store_near/3): the
    cost of a motion does not grow with the number of parts.
*/

:- module(planner,
          [ stack/4,                      % +A, +B, +C, +[X,Y,Z]
            assemble/3,                   % +A, +B, +[X,Y,Z]
            putOn/2,                      % +A, +B
            fetchFromTo/2,                % +A, +[X,Y,Z]
            mate/2,                       % +A, +B
            fasten/2,                     % +A, +B
            fetch/1,                      % +Object
            placeAt/1,                    % +[X,Y,Z]
            approach/1,                   % +[X,Y,Z]
            depart/0,
            depart/1,                     % -DistReturned
            moveArm/1,                    % +[X,Y,Z]
            rotateGripper/1,              % +Degrees
            grip/0,
            unGrip/0,
            world/0,
            world/1,                      % +svg(File)
            remove/1,                     % +Object
            rename/2,                     % +Object, +NewName
            insert/1,                     % +Object
            insert/3,                     % +Object, +[X,Y,Z], +[L,W,H]
            speed/1,                      % +0..15
            connected/1,                  % +yes/no
            robotPort/1,                  % +Path
            saveMoves/1,                  % +yes/no/File
            traceMoves/1,                 % +yes/no
            autoAnswer/1,                 % +yes/no/ask
            safePlacement/1,              % +yes/no
            help/0,
            initialize/0,
            initialize/1,                 % +WorldFile
            exitsys/0,
            loc/3,                        % ?Object, ?[X,Y,Z], ?[Pitch,Roll,Grip]
            feat/2,                       % ?Object, ?[L,W,H]
            holding/1,                    % ?Object
            arm/2,                        % ?[X,Y,Z], ?[Pitch,Roll,Grip]
            attr/3,                       % ?Object, ?Key, ?Value
            set_attr/3,                   % +Object, +Key, +Value
            clear_attr/2,                 % +Object, +Key
            last_failure/1,               % -Reason
            reach_problem/2,              % +[X,Y,Z], -Why
            motionCommand/3,              % the assembly flag (thesis name)
            picture_target/3,             % +File, -Target, -Problem
            replace_file_text/3,          % +File, +Text, -Why
            current_world/1,              % -World (world.pl term)
            set_world/1                   % +World
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled, for this file (issue 11)
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(error)).
:- use_module(world).
:- use_module(world_store).
:- use_module(motion).
:- use_module(console).
:- use_module(miclog).
:- use_module(ask).
:- use_module(render).
%   Loaded when first used (a world file, a picture): half of the
%   planner's start-up was loading them, and most sessions need neither.
%   robot.pl (CALC) is small and every motion needs it: loaded now (it
%   loads calc.so itself when first asked).
:- autoload(worldfile, [worldfile_load/2, worldfile_load/3]).
:- autoload(svg, [cell_svg/1]).
:- use_module(robot, []).

:- dynamic
    setting/2,              % speed, auto_answer, safe_placement, connected, port
    motionCommand/3,        % motionCommand(assemble, First, Second)
    in_task/0,              % a user task is running (outermost call only reports)
    last_failure_/1,        % the reason of the last failed task
    reserved/1,             % boxes that clearing must not fill
    robot_state/1,          % unknown | loaded | absent
    planner_dir/1.

:- prolog_load_context(directory, D), retractall(planner_dir(_)), assertz(planner_dir(D)).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Constants of the cell (§3.2.4) and of the arm.
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

clear_stack([2,-5,0]).
collide_stack([2,5,0]).
open_width(3).
safe_height(5).              % depart raises the arm at least to here
safe_margin(1).              % ... and at least this far above every top

default_setting(speed, 10).
default_setting(auto_answer, ask).
default_setting(safe_placement, no).
default_setting(connected, no).

setting_value(K, V) :-
    (   setting(K, V0) -> V = V0 ; default_setting(K, V) ).

set_setting(K, V) :-
    retractall(setting(K, _)), assertz(setting(K, V)).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The current world.
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  current_world(-W) is det.  The whole world, as one world.pl term.
current_world(W) :- world_store_world(W).

%!  set_world(+W) is det.
set_world(W) :- world_store_set(W).

cw(W) :- current_world(W).

held(H) :- world_store_held(H).

%   Named objects are unique, so with the name given these are det.
loc(O, L, Ori) :-
    (   atom(O) -> world_store_object(O, L0, Ori0, _, _), L = L0, Ori = Ori0
    ;   cw(W), world_object(W, O, L, Ori, _)
    ).
feat(O, F) :-
    (   atom(O) -> world_store_object(O, _, _, F0, _), F = F0
    ;   cw(W), world_object(W, O, _, _, F)
    ).
holding(H) :- held(H).
arm(L, O) :- world_store_arm(arm(L, O)).

attr(O, K, V) :-
    (   atom(O), atom(K)
    ->  world_store_object(O, _, _, _, As), memberchk(K-V0, As), V = V0
    ;   cw(W), world_object_attrs(W, O, As), member(K-V, As)
    ).

%   The local world for questions about Object: it, and every object whose
%   footprint meets its own (what rests on it, what it rests on).
near_object(O, W) :-
    (   world_store_object(O, L, _, _, _)
    ->  near_box_at(O, L, _, W)
    ;   world_store_near([O], [], W)
    ).

%   The local world for Held (or nothing) coming down at Loc.
near_landing(H, L, W) :-
    (   H \== nothing, world_store_object(H, _, Ori, F, _)
    ->  box_at(F, Ori, L, Box), world_store_near([H], [Box], W)
    ;   world_store_near([], [L], W)
    ).

%   Object's box if it stood at Loc, and the local world around it there.
near_box_at(O, L, Box, W) :-
    world_store_object(O, _, Ori, F, _),
    box_at(F, Ori, L, Box),
    world_store_near([O], [Box], W).

%!  set_attr(+Object, +Key, +Value) is semidet.
%
%   A task like the others: an unknown part, a key that is not an atom or
%   a value that is not an atom or a finite number is refused with one
%   line.  A string value is kept as the atom of its text ("dark red" and
%   'dark red' are the same value, spaces and all).
set_attr(O, K, V) :-
    user_task(set_attr(O,K,V),
              ( object_arg(O), attr_key_arg(K), attr_value_arg(V, V1),
                world_store_update(O, put_attr(K, V1)) )).

clear_attr(O, K) :-
    user_task(clear_attr(O,K),
              ( object_arg(O), attr_key_arg(K),
                world_store_update(O, del_attr(K)) )).

attr_key_arg(K) :-
    (   atom(K), K \== '' -> true ; fail_task("~q is not an attribute name", [K]) ).

attr_value_arg(V0, V) :-
    (   string(V0) -> atom_string(V, V0) ; V = V0 ),
    (   world_attr_value_problem(V, Why) -> fail_task("~w", [Why]) ; true ).

put_attr(K, V, obj(N,L,O,F,As0), obj(N,L,O,F,As)) :-
    (   selectchk(K-_, As0, As1) -> true ; As1 = As0 ),
    append(As1, [K-V], As).
del_attr(K, obj(N,L,O,F,As0), obj(N,L,O,F,As)) :-
    exclude(key_is(K), As0, As).

key_is(K, K1-_) :- K1 == K.

%!  last_failure(-Reason) is semidet.  Why the last user task failed;
%   fails when it succeeded.
last_failure(R) :- last_failure_(R).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Reports.  Everything the rule base says is an event (motion.pl).
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

say(F, As) :- motion_notify(say(F, As)).
summary(F, As) :- motion_notify(summary(F, As)).
comment(F, As) :- motion_notify(comment(plain, F, As)).
correction(F, As) :- motion_notify(comment(correction, F, As)).

%!  fail_task(+Format, +Args)
%
%   Ends the running task with a one-line reason.
fail_task(F, As) :-
    maplist(display_arg, As, Ds),
    format(atom(R), F, Ds),
    throw(planner_failure(R, [])).

%!  user_task(+Goal, :Body) is semidet.
%
%   The boundary of every user-facing predicate.  Only the outermost call
%   reports: it tells the listeners a task started, turns a failure into
%   one line (and the steps left undone), and always drops the assembly
%   flag.  Inner calls just run.
user_task(Goal, Body) :-
    (   in_task
    ->  call(Body)
    ;   setup_call_cleanup(
            assertz(in_task),
            run_user_task(Goal, Body),
            ( retractall(in_task), retractall(motionCommand(_,_,_)),
              retractall(reserved(_)) ))
    ).

run_user_task(Goal, Body) :-
    retractall(last_failure_(_)),
    motion_notify(task_started(Goal)),
    catch(( once(Body) -> Ok = true ; Ok = false ),
          planner_failure(R, Undone),
          ( report_failure(R, Undone), Ok = failed )),
    (   Ok == true
    ->  motion_notify(task_done(Goal))
    ;   Ok == false
    ->  goal_text(Goal, T), report_failure(T, []), fail
    ;   fail
    ).

report_failure(R, Undone) :-
    retractall(last_failure_(_)), assertz(last_failure_(R)),
    motion_notify(task_failed(R, Undone)).

%!  subtask(+Kind, :Body) is semidet.
%
%   The boundary of a subtask inside a user task: the listeners hear
%   subtask_started(Kind) before Body and subtask_ended(Kind, done) or
%   subtask_ended(Kind, failed) after it (also when Body raises the
%   task's failure, which then travels on).  Kind names the subtask as
%   data (motion.pl has the list), so a listener such as the event
%   memory (memory.pl) never reads report text.  Body runs once.
:- meta_predicate subtask(+, 0).
subtask(Kind, Body) :-
    motion_notify(subtask_started(Kind)),
    catch(( once(Body) -> Ok = done ; Ok = failed ), E, true),
    (   nonvar(E)
    ->  motion_notify(subtask_ended(Kind, failed)), throw(E)
    ;   motion_notify(subtask_ended(Kind, Ok)), Ok == done
    ).

%!  run_steps(+Steps) is det.
%
%   Runs a task's subtasks in order.  On failure the reason travels up
%   with the subtasks not done: the failing one (or what an inner task
%   left undone of it) and the rest.
run_steps([]).
run_steps([S|Ss]) :-
    catch(step(S), planner_failure(R, U0),
          ( ( U0 == [] -> U1 = [S] ; U1 = U0 ),
            append(U1, Ss, U),
            throw(planner_failure(R, U)) )),
    run_steps(Ss).

step(fetchFromTo(A, L)) :- fetchFromTo_(A, dest(L), task).
step(putOn(A, B))       :- putOn_(A, B).
step(mate(A, B))        :- mate_(A, B).
step(fasten(A, B))      :- fasten_(A, B).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Checks at the boundary: what can be checked before the first motion.
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

object_arg(O) :-
    (   \+ atom(O) -> fail_task("~q is not an object name", [O])
    ;   world_name_problem(O, Why) -> fail_task("~w", [Why])
    ;   must_exist(O)
    ).

must_exist(O) :-
    (   world_store_object(O, _, _, _, _) -> true
    ;   fail_task("there is no object ~w in the world", [O])
    ).

%   A location is three finite numbers; one far outside the work space
%   (beyond 1000 in) is refused here, with the range check's words, so no
%   task computes with a 1e308.
location_arg(L0, L) :-
    (   \+ ( is_list(L0), length(L0, 3), maplist(number, L0) )
    ->  fail_task("~w is not a location [X,Y,Z]", [L0])
    ;   \+ maplist(finite_number, L0)
    ->  fail_task("~w is not a location [X,Y,Z]: its coordinates must be finite numbers", [L0])
    ;   L0 = [X,Y,Z], member(V, L0), abs(V) > 1000
    ->  world_point_problem(p(X,Y,Z,-90,0,0), Why),
        fail_task("~w is out of range: ~w", [L0, Why])
    ;   L = L0
    ).

distinct(A, B) :-
    (   A == B -> fail_task("~w cannot be used with itself", [A]) ; true ).

%!  part_reachable(+Object) is det.  The arm can get at Object where it is.
part_reachable(O) :-
    loc(O, L, _),
    (   catch(reachable(L), planner_failure(R, _), true), nonvar(R)
    ->  fail_task("~w cannot be fetched where it is: ~w", [O, R])
    ;   true
    ).

%!  reach_problem(+Loc, -Why) is semidet.
%
%   Why placeAt(Loc) would be out of range (reachable/1's check, with the
%   arm's present pitch, roll and grip); fails when the arm can reach it.
%   Pragma uses it to choose spots ("put part1 next to part3").
reach_problem(L, Why) :-
    catch(( reachable(L), fail ), planner_failure(Why, _), true).

%!  reachable(+Loc) is det.
%
%   The destination and the safe point above it are within the arm's
%   range, for the arm's present pitch, roll and grip.
reachable([X,Y,Z]) :-
    arm_point(p(_,_,_,P,R,G)),
    point_check(p(X,Y,Z,P,R,G)),
    safe_z(S0), S is max(S0, Z + 1),
    point_check(p(X,Y,S,P,R,G)).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Range checking.  The planner's own check is the simple one the thesis
   describes (§3.2.1); CALC's kinematics (robot.pl, when calc.so is
   built) check joint limits exactly before anything is sent.
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

point_check(Pt) :-
    (   point_problem(Pt, Why)
    ->  Pt = p(X,Y,Z,_,_,_),
        fail_task("~w is out of range: ~w", [[X,Y,Z], Why])
    ;   true
    ).

point_problem(Pt, Why) :-
    (   simple_problem(Pt, Why0) -> Why = Why0
    ;   robot_loaded, robot:robot_check(Pt, rejected(Why0)) -> Why = Why0
    ).

%   world.pl's world_point_problem/2: the same check world files use for
%   the arm, total on any number.
simple_problem(Pt, Why) :-
    world_point_problem(Pt, Why).

robot_loaded :-
    (   robot_state(S) -> S == loaded
    ;   planner_dir(D),
        atomic_list_concat([D, '/robot.pl'], F),  % not filesex: its predicate_options cost 20 ms
        (   exists_file(F),
            catch(( use_module(F), robot:robot_available ), E,
                  ( print_message(warning, E), fail ))
        ->  assertz(robot_state(loaded))
        ;   assertz(robot_state(absent)), fail
        )
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Motion primitives: the only place the arm moves.
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

arm_point(p(X,Y,Z,P,R,G)) :-
    (   world_store_arm(arm([X,Y,Z], [P,R,G])) -> true
    ;   fail_task("the arm's position is unknown after a fault on the serial line; re-synchronise with connected(yes)", [])
    ).

%!  perform(+Kind, +To) is det.
%
%   Kind is move, open, grip(Width) or rotate(Degrees).  Checks the target,
%   has the actuator move the arm, makes the world follow the arm to where
%   it really stopped, then tells the listeners.
perform(Kind, To) :-
    arm_point(From),
    point_check(To),
    setting_value(speed, Speed),
    motion_actuate(From, To, Speed, Outcome),
    outcome(Outcome, Kind, From, To).

outcome(ok, Kind, From, To) :-
    arrive(Kind, To),
    held(H),
    event(Kind, From, To, H, E),
    motion_notify(E).
outcome(rejected(Why), _, _, p(X,Y,Z,_,_,_)) :-
    fail_task("CALC refused to move to ~w: ~w", [[X,Y,Z], Why]).
outcome(stopped(Actual), _, From, p(X,Y,Z,_,_,_)) :-     % no reason given: the STOP key
    arrive(move, Actual),
    held(H),
    motion_notify(moved(From, Actual, H)),
    Actual = p(AX,AY,AZ,_,_,_),
    fail_task("the arm stopped at ~w before reaching ~w (STOP key)", [[AX,AY,AZ], [X,Y,Z]]).
outcome(stopped(Actual, fault(_, Moved, Why)), _, From, p(X,Y,Z,_,_,_)) :-
    %   robot.pl: the registers were read back, Actual is where the arm
    %   is; Moved says how far it got, Why names the fault.
    arrive(move, Actual),
    held(H),
    (   Moved == none -> true ; motion_notify(moved(From, Actual, H)) ),
    Actual = p(AX,AY,AZ,_,_,_),
    (   Moved == none
    ->  fail_task("the arm did not move from ~w toward ~w: ~w", [[AX,AY,AZ], [X,Y,Z], Why])
    ;   Moved == all
    ->  fail_task("the arm reached ~w, but the move was not confirmed: ~w", [[X,Y,Z], Why])
    ;   fail_task("the arm stopped at ~w before reaching ~w: ~w", [[AX,AY,AZ], [X,Y,Z], Why])
    ).
outcome(interrupted, _, p(FX,FY,FZ,_,_,_), p(X,Y,Z,_,_,_)) :-
    fail_task("stopped by Ctrl-C at ~w, before the move to ~w", [[FX,FY,FZ], [X,Y,Z]]).
outcome(lost(fault(Kind, _, Why)), _, _, _) :- !,
    world_store_set_arm_unknown,
    (   Kind == restart                 % contact is fine, the registers were reset
    ->  fail_task("the arm's position is unknown: ~w; check where it is, then connected(yes)", [Why])
    ;   fail_task("lost contact with the arm: ~w; nothing moves until connected(yes)", [Why])
    ).
outcome(lost(Why), _, _, _) :-
    world_store_set_arm_unknown,
    fail_task("lost contact with the arm (~w); its position is unknown until connected(yes)", [Why]).

arrive(Kind, p(X,Y,Z,P,R,G)) :-
    world_store_set_arm([X,Y,Z], [P,R,G]),
    (   Kind = rotate(D), world_store_held(H), H \== nothing
    ->  world_store_update(H, roll_by(D))
    ;   true
    ).

roll_by(D, obj(N,L,[P,R0,G],F,A), obj(N,L,[P,R,G],F,A)) :- R is R0 + D.

event(move, From, To, H, moved(From, To, H)).
event(open, From, To, _, opened(From, To)).
event(grip(Wd), From, To, _, gripped(From, To, Wd)).
event(rotate(D), From, To, H, rotated(D, H, From, To)).

move_arm([X,Y,Z]) :-
    arm_point(p(_,_,_,P,R,G)),
    perform(move, p(X,Y,Z,P,R,G)).

%!  safe_z(-Z) is det.
%
%   The height for travelling: 5 in (the thesis's depart), or 1 in above
%   the highest top in the cell when a stack is taller than that.
safe_z(S) :-
    world_store_held(H),
    world_store_max_top(H, Top),
    safe_height(S0), safe_margin(M),
    S is max(S0, Top + M).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   ARM MOTION CMDS (Table 3-1)
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

depart_(Dist) :- subtask(depart, depart_body(Dist)).

depart_body(Dist) :-
    comment("PREDICATE: Depart", []),
    say("==Departing arm==", []),
    arm_point(p(X,Y,Z,_,_,_)),
    safe_z(S),
    (   Z < S - 1.0e-6
    ->  move_arm([X,Y,S]), Dist is S - Z
    ;   Dist = 0
    ).

%!  approach_(+Loc, +Mode) is det.
%
%   Mode fetch: going to grip an object at Loc; place: putting the held
%   object down at a task's destination (collisions are resolved here);
%   auto: putting it at a spot the planner chose (stacks, NearBy).
approach_(L, Mode) :- subtask(approach(L), approach_body(L, Mode)).

approach_body(L, Mode) :-
    comment("PREDICATE: Approach Location", []),
    depart_(_),
    say("==Moving Above Drop Point==", []),
    safe_z(S), L = [X,Y,_],
    move_arm([X,Y,S]),
    say("==Moving arm TO Drop Point==", []),
    drop_point(Mode, L, L1),
    open_if_empty,
    move_arm(L1).

open_if_empty :-
    held(H), arm_point(p(_,_,_,_,_,G)), open_width(O),
    (   H == nothing, G < O - 1.0e-6 -> unGrip_ ; true ).

drop_point(fetch, L, L).
drop_point(auto, L, L1) :-
    held(H), near_landing(H, L, W),
    world_landing(W, L, H, L0),
    (   H \== nothing, \+ spot_safe(H, L0)
    ->  free_spot(H, L, L1),
        say("  ~w is not free: placing ~w at ~w instead.", [L0, H, L1])
    ;   L1 = L0
    ).
drop_point(place, L, L1) :-
    held(H),
    (   H \== nothing, motionCommand(assemble, H, _)
    ->  enforce_clear(L, H), L1 = L
    ;   H \== nothing, setting_value(safe_placement, yes)
    ->  near_landing(H, L, W0), world_landing(W0, L, H, L0),
        enforce_clear(L0, H),
        near_landing(H, L, W), world_landing(W, L, H, L1)
    ;   near_landing(H, L, W), world_landing(W, L, H, L1)
    ).

%!  offenders(+Loc, +Held, -Names) is det.
%
%   What must leave Loc before Held may occupy it exactly: the object
%   holding the point (the thesis's test, and the first named), then every
%   other object sharing volume with Held's box there or standing over it
%   in its column (Held comes down from above).  With safePlacement(yes)
%   also those that would make Held rest on two objects, touch one from
%   below, or rest on one with its centre off it.
offenders(L, H, Os) :-
    near_box_at(H, L, Box, W),
    findall(O, world_point_occupant(W, L, H, O), Os0),
    world_column_offenders(W, Box, H, Os1),
    (   setting_value(safe_placement, yes)
    ->  world_box_offenders(W, Box, H, Os2),
        off_centre_supports(W, H, L, Os3)
    ;   Os2 = [], Os3 = []
    ),
    append([Os0, Os1, Os2, Os3], Os4),
    list_to_set(Os4, Os).

%   The objects H would rest on at L, when its centre would be over none.
off_centre_supports(W0, H, L, Os) :-
    world_update_object(W0, H, set_loc(L), W),
    (   world_centre_supported(W, H) -> Os = []
    ;   findall(S, world_rests_on(W, H, S), Os)
    ).

enforce_clear(L, H) :-
    offenders(L, H, Os),
    (   Os = [O|_]
    ->  subtask(clear_spot(L, H), clear_spot_(L, H, O))
    ;   true
    ).

clear_spot_(L, H, O) :-
    say("**** Collision Warning: ~w found at ~w ****", [O, L]),
    say("Clearing ~w.", [L]),
    correction("CORRECTION PREDICATE: Clear Space", []),
    world_store_object(H, _, Ori, Feat, _), box_at(Feat, Ori, L, Box),
    with_reserved(Box, with_reserved(above(H), clear_space(L, H, 20))),
    restore_gripper(H, L).

clear_space(L, H, N) :-
    offenders(L, H, Os),
    (   Os == []
    ->  true
    ;   N =< 0
    ->  fail_task("cannot clear ~w", [L])
    ;   Os = [O|_],
        fetch_(O),
        collide_stack(C),
        auto_spot(C, O, Spot),
        note_spot(C, O, Spot),
        placeAt_(Spot, auto),
        N1 is N - 1,
        clear_space(L, H, N1)
    ).

restore_gripper(H, L) :- subtask(restore(H, L), restore_gripper_(H, L)).

restore_gripper_(H, L) :-
    say("---->Restoring previous gripper object<----", []),
    correction("CORRECTION PREDICATE: Restore Gripper Object", []),
    (   held(H)
    ->  true
    ;   clear_top_of(H, nothing),
        loc(H, SL, _),
        approach_(SL, fetch),
        grip_
    ),
    approach_(L, place).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Spots chosen by the planner, and safePlacement(yes).
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  auto_spot(+Nominal, +Moved, -Spot) is det.
%
%   Where Moved goes when the planner puts it on the collide stack or
%   NearBy: the nominal spot, where Moved lands passively on what it finds
%   (the collide stack grows upward, as in Appendix F), when that landing
%   is safe (spot_safe/2); else the nearest free spot on the table.
auto_spot(Nominal, Moved, Spot) :-
    near_landing(Moved, Nominal, W), world_landing(W, Nominal, Moved, L0),
    (   spot_safe(Moved, L0) -> Spot = Nominal
    ;   free_spot(Moved, Nominal, Spot)
    ).

%!  store_spot(+Held, -Spot) is det.
%
%   Where the gripper's object is stored while the gripper is needed: on
%   the table at the clear stack [2,-5,0] if its footprint there touches no
%   part (so it is put on, under or into none, and on no part about to be
%   fetched), stays out of the space tasks keep free and is in reach; else
%   the nearest such spot.  Either way with both safePlacement settings.
store_spot(H, Spot) :-
    clear_stack(C),
    free_spot(H, C, Spot).

%!  note_spot(+Nominal, +Moved, +Spot) is det.  Says so when Spot is not Nominal.
note_spot(Nominal, Moved, Spot) :-
    (   same_point(Nominal, Spot) -> true
    ;   say("  ~w is not free: placing ~w at ~w instead.", [Nominal, Moved, Spot])
    ).

%!  spot_safe(+Object, +Landing) is semidet.
%
%   The planner may put Object down at Landing (where it comes to rest):
%   it shares no volume with any part and nothing stands over it, it stays
%   out of the space tasks in progress keep free (which includes the piles
%   on objects about to be fetched), and the arm can reach it.  With
%   safePlacement(yes) it must also rest on the table or on exactly one
%   part, touch none from below, and have its centre over its support.
spot_safe(O, L) :-
    near_box_at(O, L, Box, W),
    world_column_offenders(W, Box, O, []),
    \+ ( reserved_box(R), boxes_overlap(Box, R) ),
    \+ simple_problem_at(L),
    \+ on_a_point(W, O, Box),
    (   setting_value(safe_placement, yes)
    ->  world_box_free(W, Box, O),
        off_centre_supports(W, O, L, [])
    ;   true
    ).

%   Nothing stays on a pyramid's point (attr shape pyramid): Box would
%   rest on one (its bottom at a pyramid's top, the footprints overlapping).
on_a_point(W, O, box(X0,X1,Y0,Y1,Z0,Z1)) :-
    world_object_attrs(W, P, As), P \== O, memberchk(shape-pyramid, As),
    world_object_box(W, P, box(A0,A1,B0,B1,_,Top)),
    abs(Top - Z0) =< 1.0e-6,
    footprints_overlap(box(X0,X1,Y0,Y1,Z0,Z1), box(A0,A1,B0,B1,Z0,Top)), !.

simple_problem_at([X,Y,Z]) :-
    arm_point(p(_,_,_,P,R,G)),
    (   point_problem(p(X,Y,Z,P,R,G), _)
    ;   safe_z(S0), S is max(S0, Z+1), point_problem(p(X,Y,S,P,R,G), _)
    ).

%!  free_spot(+Moved, +Near, -Spot) is det.
%
%   The nearest spot on the table, on rings of 0.25 in around Near, where
%   Moved's footprint touches no other object and the arm can reach.
free_spot(O, [X0,Y0|_], Spot) :-
    (   ring_point([X0,Y0], [X1,Y1]),
        near_box_at(O, [X1,Y1,0], Box, W),
        \+ ( world_object_box(W, N, B), N \== O, footprints_overlap(Box, B) ),
        \+ ( reserved_box(R), footprints_overlap(Box, R) ),
        \+ simple_problem_at([X1,Y1,0])
    ->  Spot = [X1,Y1,0]
    ;   fail_task("no free spot on the table near ~w for ~w", [[X0,Y0], O])
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   OBJECT tasks
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

fetch_(O) :- subtask(fetch(O), fetch_body(O)).

fetch_body(O) :-
    comment("PREDICATE: Fetch ~w", [O]),
    must_exist(O),
    (   held(O)
    ->  true
    ;   clear_top_of(O, nothing),
        (   held(H), H \== nothing -> clear_gripper(O) ; true ),
        loc(O, L, _),
        approach_(L, fetch),
        grip_
    ).

%!  clear_top_of(+Object, +Keep) is det.
%
%   Asks to clear, and clears, whatever rests on Object (except Keep),
%   one object at a time; the offending object goes to the collide stack,
%   or NearBy when Object itself stands in the collide stack.
clear_top_of(O, Keep) :-
    subtask(clear_top(O), with_reserved(above(O), clear_top_of(O, Keep, 8))).

clear_top_of(O, Keep, N) :-
    near_object(O, W), world_on_top_of(W, O, Tops0),
    held(H), exclude(is_either(H, Keep), Tops0, Tops),
    (   Tops = [T|_]
    ->  say("  ~w has ~w on top of it.", [O, T]),
        format(atom(Q), "  Want to clear the top of ~w (y or n)?", [O]),
        setting_value(auto_answer, Mode),
        (   N =< 0
        ->  fail_task("cannot clear the top of ~w: ~w keeps coming back", [O, T])
        ;   ask_yes_no(Mode, Q)
        ->  correction("CORRECTION PREDICATE: Clear Top Of ~w", [O]),
            near_top_spot(O, T, W1), top_spot_nominal(W1, O, T, S0), top_spot(O, T, S),
            note_spot(S0, T, S),
            fetchFromTo_(T, top_spot(O, T), auto),
            N1 is N - 1,
            clear_top_of(O, Keep, N1)
        ;   fail_task("~w has ~w on top of it and its top was not cleared", [O, T])
        )
    ;   true
    ).

is_either(A, B, T) :- ( T == A ; T == B ), !.

%   The collide stack, unless putting T there "would not help" (§3.2.4):
%   when the collide stack stands on the object being cleared (Appendix
%   F), or on space a task keeps free.  Then T goes NearBy the object at
%   the bottom of the collide stack.  A spot where T would not be safe
%   (auto_spot/3: on the cleared object's pile again, in reserved space)
%   is replaced by a free one.
top_spot(O, T, Spot) :-
    near_top_spot(O, T, W),
    top_spot_nominal(W, O, T, S0),
    auto_spot(S0, T, Spot).

%   What top_spot_nominal/4 asks about: O, T and the collide stack's column.
near_top_spot(O, T, W) :-
    collide_stack(C),
    world_store_near([O, T], [C], W).

top_spot_nominal(W, O, T, S0) :-
    collide_stack(C),
    (   ( in_footprint_of(W, C, O) ; reserved_box(R), point_in_box_xy(C, R) ),
        collide_base(W, C, T, Base)
    ->  nearby_spot(W, Base, T, S0)
    ;   S0 = C
    ).

in_footprint_of(W, P, O) :-
    world_object_box(W, O, Box), point_in_box_xy(P, Box).

point_in_box_xy([X,Y|_], box(X0,X1,Y0,Y1,_,_)) :-
    X >= X0, X =< X1, Y >= Y0, Y =< Y1.

collide_base(W, C, T, Base) :-
    findall(Z-N, ( world_object(W, N, [_,_,Z], _, _), N \== T, in_footprint_of(W, C, N) ), Ps),
    keysort(Ps, [_-Base|_]).

clear_gripper(For) :- held(H), subtask(store(H, For), clear_gripper_(For)).

clear_gripper_(For) :-
    correction("CORRECTION PREDICATE: Clear Gripper Of Object ~w", [For]),
    held(H), clear_stack(C),
    store_spot(H, Spot),
    (   same_point(Spot, C) -> true
    ;   say("  ~w is not free: storing ~w at ~w instead.", [C, H, Spot])
    ),
    say("---->Storing object in gripper at ~w<----", [Spot]),
    approach_(Spot, auto),
    unGrip_,
    depart_(_).

%!  fetchFromTo_(+Object, +Dest, +Purpose) is det.
%
%   Dest is dest([X,Y,Z]) or on(Other): "on Other" follows Other should
%   clearing Object's top move it.
fetchFromTo_(A, Dest, Purpose) :-
    subtask(fetchFromTo(A, Dest), fetchFromTo_body(A, Dest, Purpose)).

fetchFromTo_body(A, Dest, Purpose) :-
    dest_point(Dest, L0),
    say("SUB TASK: FETCH FROM TO. Fetching ~w and placing at ~w.", [A, L0]),
    comment("SUB TASK: Fetch ~w TO Location", [A]),
    (   Purpose == task
    ->  with_reserved(column(Dest, A), ( fetch_(A), dest_point(Dest, L), placeAt_(L, Purpose) ))
    ;   fetch_(A),
        dest_point(Dest, L),
        (   same_point(L, L0) -> true
        ;   say("  ~w is no longer a good place: placing ~w at ~w instead.", [L0, A, L])
        ),
        placeAt_(L, Purpose)
    ).

dest_point(dest(L), L).
dest_point(on(B), L) :- loc(B, L, _).
dest_point(top_spot(O, T), L) :- top_spot(O, T, L).

%!  reserved_box(-Box) is nondet.
%
%   The space tasks in progress keep free, as it is now: a destination's
%   column follows the object it stands on, and above(O) is the column
%   over O while its top is cleared for a fetch (nothing may land there).
reserved_box(Box) :-
    reserved(R),
    (   R = column(Dest, A)
    ->  dest_column(Dest, A, Box)
    ;   R = above(O)
    ->  world_store_object(O, L, Ori, F, _), box_at(F, Ori, L, box(X0,X1,Y0,Y1,_,Top)),
        Box = box(X0,X1,Y0,Y1,Top,1000)
    ;   Box = R
    ).


%!  dest_column(+Dest, +Object, -Box) is det.
%
%   The space a task's destination needs kept free while the planner
%   clears things out of the way: the column Object will fill, above the
%   destination point or above the top of the object to put it on.
dest_column(Dest, A, box(X0,X1,Y0,Y1,Z,1000)) :-
    ( Dest = on(B) -> Ns = [A, B] ; Ns = [A] ),
    world_store_near(Ns, [], W),
    world_object(W, A, _, Ori, Feat),
    (   Dest = on(B)
    ->  world_object_box(W, B, box(_,_,_,_,_,Z)),
        world_object(W, B, [X,Y,_], _, _)
    ;   Dest = dest([X,Y,Z])
    ),
    box_at(Feat, Ori, [X,Y,Z], box(X0,X1,Y0,Y1,_,_)).

:- meta_predicate with_reserved(+, 0).
%   Box is kept free while G runs (once: the reservation must not outlive
%   it through a choice point).
with_reserved(Box, G) :-
    setup_call_cleanup(asserta(reserved(Box), Ref), once(G), erase(Ref)).

placeAt_(L, Purpose) :- subtask(placeAt(L), placeAt_body(L, Purpose)).

placeAt_body(L, Purpose) :-
    comment("PREDICATE: Place At Location", []),
    (   Purpose == auto -> Mode = auto ; Mode = place ),
    approach_(L, Mode),
    unGrip_,
    depart_(_).

putOn_(A, B) :- subtask(putOn(A, B), putOn_body(A, B)).

putOn_body(A, B) :-
    say("SUB TASK: PUT ON. Put ~w on ~w.", [A, B]),
    comment("SUB TASK: Put ~w ON ~w", [A, B]),
    must_exist(A), must_exist(B), distinct(A, B),
    (   world_store_near([A, B], [], W0), world_rests_on(W0, A, B), \+ held(A)
    ->  true
    ;   clear_top_of(B, A),
        fetchFromTo_(A, on(B), task),
        (   world_store_near([A, B], [], W), world_rests_on(W, A, B) -> true
        ;   fail_task("~w did not come to rest on ~w", [A, B])
        )
    ).

mate_(A, B) :- subtask(mate(A, B), mate_body(A, B)).

mate_body(A, B) :-
    say("SUB TASK: MATE. Mating ~w to ~w .", [A, B]),
    comment("SUB TASK: Mate ~w TO ~w", [A, B]),
    must_exist(A), must_exist(B), distinct(A, B),
    world_store_near([A, B], [], W),
    (   world_rests_on(W, B, A) -> Top = B
    ;   world_rests_on(W, A, B) -> Top = A
    ;   putOn_(A, B), Top = A
    ),
    twist_(Top).

twist_(X) :- subtask(twist(X), twist_body(X)).

twist_body(X) :-
    say("SUB TASK: TWIST. Twisting ~w.", [X]),
    comment("SUB TASK: Twist ~w", [X]),
    (   held(X)
    ->  true
    ;   held(nothing), arm_point(p(AX,AY,AZ,_,_,_)), loc(X, [X1,Y1,Z1], _),
        same_number(AX, X1), same_number(AY, Y1), AZ >= Z1
    ->  clear_top_of(X, nothing),
        open_if_empty,
        move_arm([X1,Y1,Z1]),
        grip_
    ;   fetch_(X)
    ),
    twist_angle(D),
    rotate_(D).

%   A mate is a quarter turn; it turns back the other way when another
%   +90 would wind the wrist past half a turn, so that repeated tasks
%   never reach the roll limit (Appendix A's first twist is +90).
twist_angle(D) :-
    arm_point(p(_,_,_,_,R,_)),
    (   R + 90 =< 180 -> D = 90 ; D = -90 ).

fasten_(A, B) :- subtask(fasten(A, B), fasten_body(A, B)).

fasten_body(A, B) :-
    say("SUB TASK: FASTEN. Fastening ~w to ~w .", [A, B]),
    comment("SUB TASK: Fasten ~w TO ~w", [A, B]),
    must_exist(A), must_exist(B), distinct(A, B),
    near_melt(A, B, W0, Near),
    (   world_rests_on(W0, A, B) -> true
    ;   fail_task("~w is not on top of ~w, so it cannot be fastened to it", [A, B])
    ),
    world_melt(W0, A, B, W),
    (   world_problem_of(W, Near, Why)
    ->  problem_text(Why, T),
        fail_task("fastening ~w to ~w would leave ~w", [A, B, T])
    ;   true
    ),
    say("SUB TASK: MELT. Melting ~w to ~w.", [A, B]),
    comment("SUB TASK: Melt ~w TO ~w (make one)", [A, B]),
    world_object(W, B, LB, OB, FB), world_object_attrs(W, B, AB),
    world_store_remove(A),
    world_store_put(obj(B, LB, OB, FB, AB)),
    say("~w has been removed from the world.", [A]),
    say("Now ~w is part of ~w.", [A, B]),
    (   world_held(W, A) -> unGrip_, depart_(_) ; true ).

%   For fastening A to B: the objects whose footprints meet A's or B's
%   grown one (Near: only they can be in a new overlap, or lose their
%   support), in a local world that also holds whatever meets theirs.
near_melt(A, B, W, Near) :-
    world_store_near([A, B], [], W1),
    world_melt(W1, A, B, W2),
    world_object_box(W1, A, BA), world_object_box(W2, B, BB),
    world_store_near([A, B], [BA, BB], W3),
    world_objects(W3, Near),
    findall(Box, ( member(N, Near), world_object_box(W3, N, Box) ), Boxes),
    world_store_near(Near, Boxes, W).

%   What world_problem/2 found, as the end of a sentence.
problem_text(overlap(A, B), T) :- format(atom(T), "~w overlapping ~w", [A, B]).
problem_text(floats(O), T) :- format(atom(T), "~w in the air", [O]).
problem_text(held_away(O), T) :- format(atom(T), "~w away from the gripper", [O]).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Gripper primitives
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

unGrip_ :-
    held(H),
    say("Released Object: ~w", [H]),
    arm_point(p(X,Y,Z,P,R,_)), open_width(O),
    perform(open, p(X,Y,Z,P,R,O)),
    release(H).

%!  release(+Held) is det.
%
%   The released object comes to rest on the highest top below it that
%   its footprint meets (or the table).
release(H) :-
    world_store_set_held(nothing),
    (   H \== nothing, world_store_object(H, [X,Y,_], _, _, _)
    ->  near_object(H, W),
        world_rest_level(W, H, Z1),
        world_store_update(H, set_loc([X,Y,Z1]))
    ;   true
    ).

set_loc(L, obj(N,_,O,F,A), obj(N,L,O,F,A)).
renamed_to(New, obj(_,L,O,F,A), obj(New,L,O,F,A)).

grip_ :-
    arm_point(p(X,Y,Z,P,R,_)),
    world_store_near([], [[X,Y]], W0),
    (   world_held(W0, H), H \== nothing -> O = H, W = W0
    ;   world_object(W0, O, L, _, _), same_point(L, [X,Y,Z]) -> near_object(O, W)
    ;   world_point_occupant(W0, [X,Y,Z], nothing, O1)
    ->  %   Objects are gripped at their bottom centre, and move with it.
        loc(O1, L1, _),
        fail_task("the gripper is inside ~w, away from the point it is gripped at (~w)", [O1, L1])
    ;   O = nothing, W = W0
    ),
    (   O \== nothing, \+ world_held(W, O), world_on_top_of(W, O, [T|_])
    ->  fail_task("~w has ~w on top of it; lifting it would leave ~w in the air", [O, T, T])
    ;   true
    ),
    say("Gripping Object: ~w", [O]),
    (   O == nothing -> Wd = 0 ; world_object(W, O, _, [_,_,Wd], _) ),
    perform(grip(Wd), p(X,Y,Z,P,R,Wd)),
    (   O == nothing -> true
    ;   world_store_set_held(O)
    ).

rotate_(D) :- subtask(rotate(D), rotate_body(D)).

rotate_body(D) :-
    comment("PREDICATE: Rotate Gripper", []),
    arm_point(p(X,Y,Z,P,R0,G)),
    R is R0 + D,
    world_store_held(H),
    (   H \== nothing,
        world_store_object(H, HL, [HP,HR0,HG], HF, _), HR is HR0 + D,
        box_at(HF, [HP,HR,HG], HL, HBox),
        world_store_near([H], [HBox], W),
        world_update_object(W, H, roll_by(D), W1),
        world_object_box(W1, H, Box),
        box_overlapping(W1, Box, H, O)
    ->  fail_task("turning ~w by ~w degrees would push it into ~w", [H, D, O])
    ;   true
    ),
    perform(rotate(D), p(X,Y,Z,P,R,G)).

%   O is an object other than Ex sharing volume with Box.
box_overlapping(W, Box, Ex, O) :-
    world_object_box(W, O, B), O \== Ex, boxes_overlap(Box, B), !.

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The user's predicates (Table 3-1)
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  stack(+A, +B, +C, +Loc) is semidet.
%
%   Stack A on B on C at Loc (§3.2.4, Appendix F).
stack(A, B, C, L0) :-
    user_task(stack(A,B,C,L0), stack_(A, B, C, L0)).

stack_(A, B, C, L0) :-
    (   ( A == B ; B == C ; C == A )
    ->  fail_task("~w and ~w and ~w are not unique! Aborting", [A, B, C])
    ;   true
    ),
    maplist(object_arg, [A,B,C]),
    location_arg(L0, L),
    reachable(L),
    maplist(part_reachable, [A,B,C]),
    maplist(feat, [A,B,C], [[_,_,HA],[_,_,HB],[_,_,HC]]),
    L = [X,Y,Z], Top is Z + HA + HB + HC,
    reachable([X,Y,Top]),
    say("STACKING: ~w ON ~w ON ~w at ~w.", [A, B, C, L]),
    comment("MAIN TASK: Stack ~w ON ~w ON ~w", [A, B, C]),
    setup_call_cleanup(
        asserta(motionCommand(assemble, C, B)),
        run_steps([fetchFromTo(C, L), putOn(B, C), putOn(A, B)]),
        retractall(motionCommand(assemble, _, _))),
    summary("Stack Operation: Completed.", []).

%!  assemble(+A, +B, +Loc) is semidet.
%
%   Assemble A and B at Loc: fetch A there, fetch B there (onto A), mate,
%   fasten B to A (Appendix A).
assemble(A, B, L0) :-
    user_task(assemble(A,B,L0), assemble_(A, B, L0)).

assemble_(A, B, L0) :-
    object_arg(A), object_arg(B), distinct(A, B),
    location_arg(L0, L),
    reachable(L),
    maplist(part_reachable, [A,B]),
    say("Assembling ~w and ~w at ~w.", [A, B, L]),
    comment("MAIN TASK: Assemble ~w TO ~w", [A, B]),
    setup_call_cleanup(
        asserta(motionCommand(assemble, A, B)),
        run_steps([fetchFromTo(A, L), fetchFromTo(B, L), mate(A, B), fasten(B, A)]),
        retractall(motionCommand(assemble, A, B))),
    summary("Assembly Task: Completed.", []).

putOn(A, B) :-
    user_task(putOn(A,B),
              ( object_arg(A), object_arg(B), distinct(A, B),
                loc(B, [X,Y,Z], _), feat(B, [_,_,HB]), feat(A, [_,_,HA]),
                T is Z + HB + HA, reachable([X,Y,T]), part_reachable(A),
                putOn_(A, B) )).

fetchFromTo(A, L0) :-
    user_task(fetchFromTo(A,L0),
              ( object_arg(A), location_arg(L0, L), reachable(L),
                part_reachable(A),
                fetchFromTo_(A, dest(L), task) )).

mate(A, B) :-
    user_task(mate(A,B), ( object_arg(A), object_arg(B), distinct(A, B), mate_(A, B) )).

fasten(A, B) :-
    user_task(fasten(A,B), ( object_arg(A), object_arg(B), distinct(A, B), fasten_(A, B) )).

fetch(O) :-
    user_task(fetch(O), ( object_arg(O), part_reachable(O), fetch_(O) )).

placeAt(L0) :-
    user_task(placeAt(L0), ( location_arg(L0, L), reachable(L), placeAt_(L, task) )).

approach(L0) :-
    user_task(approach(L0),
              ( location_arg(L0, L), reachable(L),
                ( held(nothing) -> Mode = fetch ; Mode = place ),
                approach_(L, Mode) )).

depart :- depart(_).
depart(D) :- user_task(depart, depart_(D)).

moveArm(L0) :-
    user_task(moveArm(L0),
              ( location_arg(L0, L), held(H),
                (   H \== nothing,
                    cw(W), world_object(W, H, _, Ori, Feat),
                    box_at(Feat, Ori, L, Box),
                    (   setting_value(safe_placement, yes)
                    ->  world_box_offenders(W, Box, H, [O|_])
                    ;   box_overlapping(W, Box, H, O)
                    )
                ->  fail_task("moving ~w to ~w would push it into ~w", [H, L, O])
                ;   true
                ),
                move_arm(L) )).

rotateGripper(D) :-
    user_task(rotateGripper(D),
              (   \+ number(D) -> fail_task("~q is not a number of degrees", [D])
              ;   \+ finite_number(D) -> fail_task("~w is not a number of degrees: it must be finite", [D])
              ;   abs(D) > 720
              ->  arm_point(p(X,Y,Z,_,_,_)),
                  fail_task("~w is out of range: beyond the roll range (+-360 degrees)", [[X,Y,Z]])
              ;   rotate_(D)
              )).

grip :- user_task(grip, grip_).
unGrip :- user_task(unGrip, ( unGrip_ )).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   OTHER USER CMDS
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

world :-
    cw(W), console_print_world(W).

%!  world(+svg(File)) is semidet.
%
%   Writes the picture of the cell (svg.pl: a top and a side view, the
%   arm drawn) to File, and says where.  Not a task: the world does not
%   change.  File is replaced whole (a temporary file beside it, then a
%   rename), and only when it is a regular file or is not there yet; a
%   directory, a device, FIFO or socket, a missing directory or one that
%   cannot be written is refused with one "Task failed:" line.  A symlink
%   is written through: its target is replaced, the link stays.
world(What) :-
    setting_command(world_(What)).

world_(svg(File0)) :- !,
    picture_ok_(File0, Target),
    cell_svg(Text),
    write_replacing(Target, Text),
    format("The picture of the cell is in ~w.~n", [Target]).
world_(What) :-
    fail_task("~q is not a picture of the world: say world(svg(File))", [What]).

%!  picture_refusal(+File, -Why) is semidet.
%
%   world(svg(File)) would be refused, because of Why (a file name that is
%   not one, or what is wrong with the path), found without writing:
%   Pragma's rehearsal refuses a request whose picture could not be
%   written before anything moves.
picture_refusal(File, Why) :-
    picture_target(File, _, Problem),
    (   Problem = name(T) -> format(atom(Why), "~q is not a file name", [T])
    ;   Problem = file(Why)
    ).

picture_ok_(File0, Target) :-
    picture_target(File0, Target, Problem),
    (   Problem == none
    ->  true
    ;   Problem = name(_)
    ->  fail_task("~q is not a file name: say world(svg(File))", [File0])
    ;   Problem = file(Why),
        fail_task("cannot write the picture to ~w: ~w", [File0, Why])
    ).

%   Target is the file a picture named File0 replaces (a symlink's
%   target); Problem is none, name(File0) or file(Why).
picture_target(File0, Target, Problem) :-
    (   string(File0) -> atom_string(File, File0) ; File = File0 ),
    (   \+ ( atom(File), File \== '' )
    ->  Target = File0, Problem = name(File0)
    ;   absolute_file_name(File, Abs),
        (   catch(read_link(Abs, _, Real), _, fail) -> Target = Real ; Target = Abs ),
        (   picture_problem(Target, Why) -> Problem = file(Why) ; Problem = none )
    ).

picture_problem(File, Why) :-
    file_directory_name(File, Dir),
    (   exists_directory(File)
    ->  Why = 'it is a directory'
    ;   exists_file(File)
    ->  (   \+ access_file(File, write) -> Why = 'permission denied'
        ;   \+ access_file(Dir, write) -> format(atom(Why), "permission denied in ~w", [Dir])
        )
    ;   catch(size_file(File, _), _, fail)
    ->  Why = 'it is not a regular file (a device, FIFO or socket)'
    ;   \+ exists_directory(Dir)
    ->  format(atom(Why), "there is no directory ~w", [Dir])
    ;   \+ access_file(Dir, write)
    ->  format(atom(Why), "permission denied in ~w", [Dir])
    ).

%   Text into File, whole or not at all (replace_file_text/3); the task
%   fails with the reason.
write_replacing(File, Text) :-
    replace_file_text(File, Text, Why),
    (   Why == none -> true
    ;   fail_task("cannot write the picture to ~w: ~w", [File, Why])
    ).

%!  replace_file_text(+File, +Text, -Why) is det.
%
%   Writes Text (UTF-8) to a temporary file in File's directory, then
%   renames it over File; Why is none, or why not (the temporary file
%   removed).  The caller checked File first (picture_target/3).
replace_file_text(File, Text, Why) :-
    current_prolog_flag(pid, Pid),
    format(atom(Tmp), "~w.~w.tmp", [File, Pid]),
    catch(setup_call_cleanup(open(Tmp, write, S, [encoding(utf8)]),
                             write(S, Text),
                             close(S)),
          E, true),
    (   var(E)
    ->  catch(rename_file(Tmp, File), E2, true)
    ;   E2 = E
    ),
    (   var(E2)
    ->  Why = none
    ;   catch(delete_file(Tmp), _, true),
        message_to_text_(E2, Why)
    ).

message_to_text_(E, T) :-
    (   E = error(Formal, _), Formal = existence_error(_, _) -> T = 'no such file or directory'
    ;   E = error(_, context(_, Msg)), atom(Msg) -> T = Msg
    ;   E = error(_, context(_, Msg)), string(Msg) -> atom_string(T, Msg)
    ;   format(atom(T), "~q", [E])
    ).

remove(O) :-
    user_task(remove(O),
              ( object_arg(O),
                near_object(O, W0),
                (   world_on_top_of(W0, O, [T|_])
                ->  fail_task("~w has ~w on top of it", [O, T])
                ;   true
                ),
                world_store_remove(O),
                (   world_store_held(O) -> world_store_set_held(nothing) ; true ),
                say("~w has been removed from the world.", [O]) )).

%!  rename(+Object, +NewName) is semidet.
%
%   Object is called NewName from now on; its place, features and
%   attributes stay ("call the biggest block superblock").  NewName must
%   be a name a world file could use and not name another object.
rename(O, New) :-
    user_task(rename(O, New),
              ( object_arg(O),
                (   \+ atom(New) -> fail_task("~q is not a name", [New])
                ;   world_name_problem(New, Why) -> fail_task("~w", [Why])
                ;   New == O -> true
                ;   world_store_object(New, _, _, _, _)
                ->  fail_task("there is already an object ~w in the world", [New])
                ;   true
                ),
                world_store_update(O, renamed_to(New)),
                (   world_store_held(O) -> world_store_set_held(New) ; true ),
                say("~w is now called ~w.", [O, New]) )).

%!  insert(+Object) is semidet.
%
%   Asks for the new object's location and features.
insert(O) :-
    user_task(insert(O),
              ( new_name_arg(O),
                read_answer("  Location of ~w [X,Y,Z]? ", [O], L),
                read_answer("  Features of ~w [L,W,H]? ", [O], F),
                insert_(O, L, F) )).

%   A name for a new part (world_name_problem/2), not yet in the world.
new_name_arg(O) :-
    (   \+ atom(O) -> fail_task("~q is not an object name", [O])
    ;   world_name_problem(O, Why) -> fail_task("~w", [Why])
    ;   world_store_object(O, _, _, _, _) -> fail_task("~w is already in the world", [O])
    ;   true
    ).

read_answer(F, As, T) :-
    format(F, As), flush_output,
    read_line_to_string(user_input, S),
    (   S == end_of_file -> fail_task("no answer (end of input)", []) ; true ),
    (   stream_property(user_input, tty(true)) -> true ; format("~w~n", [S]) ),
    catch(term_string(T, S), _, fail_task("cannot read ~q", [S])).

%!  insert(+Object, +Loc, +Feat) is semidet.
insert(O, L, F) :-
    user_task(insert(O,L,F), insert_(O, L, F)).

insert_(O, L0, F) :-
    new_name_arg(O),
    (   \+ ( is_list(L0), length(L0, 3), maplist(number, L0) )
    ->  fail_task("~w is not a location [X,Y,Z]", [L0])
    ;   world_loc_problem(L0, WhyL)
    ->  fail_task("~w cannot be inserted: ~w", [O, WhyL])
    ;   L = L0
    ),
    (   is_list(F), length(F, 3), maplist([V]>>(number(V), V > 0), F)
    ->  true
    ;   fail_task("~w are not features [L,W,H] (positive numbers)", [F])
    ),
    (   world_feat_problem(F, WhyF) -> fail_task("~w", [WhyF]) ; true ),
    F = [_,Wd,_], G is min(Wd, 3),
    Ori = [-90,0,G],
    box_at(F, Ori, L, Box),
    world_store_near([], [Box], W),
    (   world_box_offenders(W, Box, O, [X|_])
    ->  fail_task("~w would overlap ~w", [O, X])
    ;   L = [_,_,Z], world_support_level(W, L, O, S), \+ same_number(S, Z)
    ->  fail_task("~w would float at ~w: nothing is under it", [O, L])
    ;   true
    ),
    world_store_add(obj(O, L, Ori, F, [])),
    say("~w inserted at ~w.", [O, L]).

speed(N) :-
    user_task(speed(N),
              (   integer(N), between(0, 15, N)
              ->  set_setting(speed, N)
              ;   fail_task("speed must be an integer 0..15, not ~w", [N])
              )).

traceMoves(yes) :- !, console_set_trace(true), format("Move trace *ENABLED*.~n").
traceMoves(no) :- !, console_set_trace(false), format("Move trace *DISABLED*.~n").
traceMoves(X) :- domain_error(yes_or_no, X).

saveMoves(no) :- !,
    miclog_stop, format("Command output *DISABLED*.~n").
saveMoves(yes) :- !,
    saveMoves('MOVES.MIC').
saveMoves(File) :-
    setting_command(save_moves_(File)).

%   A path that cannot be a MOVES.MIC (no such directory, a directory, a
%   device or FIFO, no permission) is refused here, once, before logging
%   starts (miclog.pl).
save_moves_(File) :-
    (   atom(File), File \== '' -> true
    ;   fail_task("~q is not a file name: use saveMoves(yes), saveMoves(no) or saveMoves(File)", [File])
    ),
    (   miclog_problem(File, Why) -> fail_task("cannot save moves to ~w: ~w", [File, Why]) ; true ),
    format("Command output *ENABLED*.~n"),
    (   cw(W), world_arm(W, [X,Y,Z], [Pi,R,G]) -> P = p(X,Y,Z,Pi,R,G) ; P = p(5,0,0,-90,0,0) ),
    miclog_start(File, P).

%!  setting_command(:Body) is semidet.
%
%   For commands that are not tasks (no task_started event, so they do
%   not name a MOVES.MIC's task): a refusal is reported as a task's is,
%   one "Task failed:" line and last_failure/1.
setting_command(Body) :-
    retractall(last_failure_(_)),
    catch(once(Body), planner_failure(R, U), ( report_failure(R, U), fail )).

autoAnswer(M) :-
    must_be(oneof([yes,no,ask]), M),
    set_setting(auto_answer, M).

safePlacement(M) :-
    must_be(oneof([yes,no]), M),
    set_setting(safe_placement, M).

robotPort(P) :-
    must_be(atom, P),
    set_setting(port, P).

%!  connected(+YesNo) is semidet.
%
%   yes: open the port (robotPort/1, else $TEACHMOVER_PORT), read where
%   the arm is, and from then on move it through CALC.  no: plan offline.
connected(yes) :- !,
    user_task(connected(yes), connect_).
connected(no) :- !,
    (   setting_value(connected, yes) -> catch(robot:robot_disconnect, _, true) ; true ),
    motion_set_actuator(none),
    set_setting(connected, no),
    format("Robot disconnected: planning offline.~n").
connected(X) :- domain_error(yes_or_no, X).

connect_ :-
    (   robot_loaded -> true
    ;   fail_task("CALC is not available (build calc/calc.so with make)", [])
    ),
    (   setting(port, Port) -> true
    ;   getenv('TEACHMOVER_PORT', Port) -> true
    ;   fail_task("no robot port: use robotPort(Path) or set TEACHMOVER_PORT", [])
    ),
    catch(( robot:robot_connect(Port), robot:robot_read(Pt) ), E,
          ( exception_text(E, T),
            fail_task("cannot connect to ~w: ~w", [Port, T]) )),
    Pt = p(X,Y,Z,P,R,G),
    gripper_agrees(G),
    cw(W0), world_set_arm(W0, [X,Y,Z], [P,R,G], W), set_world(W),
    motion_set_actuator(robot_actuate),
    set_setting(connected, yes),
    say("Connected to the TeachMover on ~w; the arm is at ~w.", [Port, [X,Y,Z]]).
%   The model says the gripper holds a part, but the grip width read back
%   is not that part's (a controller restart, or the part slipped): the
%   model lets go of it where it was, and it comes to rest on what is
%   below; the user is asked to check.
gripper_agrees(G) :-
    cw(W0),
    (   world_held(W0, H), H \== nothing,
        world_object(W0, H, L, [_,_,Wd], _),
        \+ robot:robot_grip_agrees(G, Wd)
    ->  release(H),
        say("The gripper reads back ~w in, not ~w's ~w in: I no longer hold ~w (it was at ~w; check it).",
            [G, H, Wd, H, L])
    ;   true
    ).

robot_actuate(From, To, Speed, Outcome) :-
    robot:robot_move(From, To, Speed, Outcome).

help :- console_help.

%!  initialize is det.
%
%   The built-in cell of Appendix A, announced as at start-up.
%   While connected(yes) the arm is where it really is: the built-in
%   cell's parts come in, the arm's pose and grip stay (see
%   initialize/1); refused while the gripper holds a part.
initialize :-
    (   setting_value(connected, yes)
    ->  setting_command(( world_initial(W0), keep_real_arm(W0, builtin, W) )),
        set_world(W), retractall(motionCommand(_,_,_)),
        console_banner, arm_kept_note(W, none), world, nl,
        format("Type help. for help.~n")
    ;   world_initial(W), set_world(W),
        retractall(motionCommand(_,_,_)),
        announce
    ).

%!  initialize(+File) is semidet.
%
%   Loads a world file (worldfile.pl); a bad file is refused with its
%   file and line, and the current world stays.
%
%   While connected(yes) the arm is where it really is, so the file's parts
%   come in but the arm keeps its real pose and grip (the model's, which
%   follows the arm after every motion; the file's arm/2, if any, is
%   ignored and the planner says so).  What the gripper holds is real too:
%   the file must say holding(Part) with Part at the arm's point when the
%   gripper holds a part, and holding(nothing) when it holds none.
%   Offline the file describes the whole cell, arm and gripper included.
initialize(File) :-
    user_task(initialize(File), initialize_(File)).

initialize_(File) :-
    (   setting_value(connected, yes)
    ->  cw(W0), W0 = w(_, Arm, _), Opts = [arm(Arm), file_arm(FileArm)]
    ;   Opts = [file_arm(FileArm)]
    ),
    (   worldfile_load(File, Opts, W1)
    ->  true
    ;   fail_task("the world file ~w was refused; the world is unchanged", [File])
    ),
    (   setting_value(connected, yes)
    ->  catch(keep_real_arm(W1, file(File), W), planner_failure(R, _),
              fail_task("the world file ~w was refused: ~w; the world is unchanged", [File, R]))
    ;   W = W1
    ),
    set_world(W),
    retractall(motionCommand(_,_,_)),
    say("World loaded from ~w.", [File]),
    (   setting_value(connected, yes) -> arm_kept_note(W, FileArm) ; true ),
    say("", []),
    world.

%!  keep_real_arm(+WNew, +Source, -W) is det.
%
%   WNew's parts with the current (real) arm and gripper.  The gripper's
%   contents must agree: a held part stays held only if WNew holds a part
%   at the arm's point; an empty gripper cannot come to hold one.
keep_real_arm(w(Os, _, HNew), Source, w(Os, Arm, HNew)) :-
    cw(w(_, Arm, H0)),
    (   H0 \== nothing, HNew == nothing
    ->  (   Source == builtin
        ->  fail_task("the gripper holds ~w and the arm is connected: put it down (unGrip or placeAt) before initialize", [H0])
        ;   fail_task("the gripper holds ~w and the arm is connected, but the file says holding(nothing): put ~w down first, or give the file a holding/1 with the part at the arm's point", [H0, H0])
        )
    ;   H0 == nothing, HNew \== nothing
    ->  fail_task("the file says holding(~w), but the connected gripper holds nothing", [HNew])
    ;   true
    ).

%   The note initialize prints while connected.
arm_kept_note(W, FileArm) :-
    (   world_arm(W, L, _)
    ->  display_arg(L, LT), format(atom(Where), "where it is, at ~w", [LT])
    ;   Where = 'where it is (unknown until connected(yes))'
    ),
    (   FileArm = at(Line)
    ->  say("The arm is connected and stays ~w; the file's arm/2 (line ~w) was ignored.", [Where, Line])
    ;   say("The arm is connected and stays ~w.", [Where])
    ).

announce :-
    console_banner,
    world, nl,
    format("Type help. for help.~n").

exitsys :-
    format("Exiting to the operating system.~n"),
    halt.

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Start-up
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

:- motion_add_listener(console, console:console_listener).
:- motion_add_listener(miclog, miclog:miclog_listener).
%   The event memory (memory.pl) registers itself as listener `memory`.
:- use_module(memory, []).

planner_start :-
    (   current_prolog_flag(rvg_embedded, true)
    ->  world_initial(W), set_world(W)
    ;   initialize
    ).

:- initialization(planner_start).
