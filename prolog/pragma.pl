/*  pragma.pl -- Pragma (thesis §4.1.2): Denote and Interpret, in Prolog.

    The thesis's open problem (§4.1.3) was two world models: Pragma's, with
    colours and sizes, and the planner's, with positions, kept in step by
    files.  Here there is one: Pragma reads the planner's world term
    (world.pl) directly, so "on", "on the table", "in the air" and a part's
    size (with its rotation) mean exactly what they mean to the planner.

    The C side (rvg-c/) keeps the RVG engine, the tokenizer, the libedit
    shell and the Editor.  For every input line it builds one term with
    SWI-Prolog's foreign interface and calls pragma_line/2:

        input(Text, Tokens, Result)
          Text    the line as typed (a string)
          Tokens  [t(Token, Stem, Attrs), ...]   Attrs: [Key-Value, ...] of
                  the token's first lexicon entry ([] when unknown)
          Result  parse(Frames)                 the accepted path's CPSR
                  unknown(Index, Suggestions)   token Index is not a word
                  fail(WordIndex, Limit)        no parse; WordIndex is the
                                                first word no path took;
                                                Limit [] or budget(Steps)
                                                when the parser's limit of
                                                production tests ran out
          Frames  [frame(Role, Words), ...]     in CPSR order; Role is the
                  grammar's `open` role (act, np, pp, ...), `and` between
                  clauses, `end` after a sentence's final punctuation
          Words   [w(Token, Stem, Suffix, Production, Attrs), ...]

    Nothing the user typed is ever turned into goal text: names, numbers
    and coordinates are atoms and numbers inside terms.

    A request is done whole or refused whole.  pragma_line/2 first
    interprets every clause against a rehearsal of the world: each clause
    is read, denoted and interpreted against the world as the clauses
    before it will have left it, and its planner goals are run with
    motion_rehearse/1 (no arm, no listeners, no MOVES.MIC).  Only when the
    whole request succeeds in rehearsal does anything move; otherwise the
    user is told which step would fail and why, and nothing is done.

    The pure core, interpret/5, maps one clause, a world and a discourse
    state to an outcome; the driver does the talking.  The questions back
    ("Which cube do you mean?", "Shall I create it?") read the next input
    line through the line reader (pragma_set_line_reader/1): in rvg that is
    the shell's own input, so a question is answered the same way whether
    a person types or a script pipes.
*/

:- module(pragma,
          [ pragma_line/2,                % +Input, -Status
            pragma_options/1,             % +Options
            pragma_set_line_reader/1,     % :Reader
            pragma_line_reader/1,         % -Reader
            pragma_reset_discourse/0,
            pragma_reset/0,
            pragma_set_start_world/1,     % +World
            pragma_world/1,               % +File
            pragma_goal_text/2,           % +Text, -Status
            pragma_words_file/1,          % -File
            pragma_load_words/0,
            pragma_word/2,                % ?Noun, ?Definition
            clauses/2,                    % +Frames, -Clauses
            interpret/5,                  % +Clause, +World, +D0, -D, -Outcome
            part_support/3,               % +World, +Name, -Support
            goal_line/2                   % +Goal, -Text
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled, for this file (issue 11)
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(occurs), [sub_term/2]).
:- use_module(library(error)).
:- autoload(library(readutil), [read_line_to_string/2]).  % lazy: its 20 ms load is off the start-up path
:- use_module(world).
%   Numbers as the user typed them, every digit kept.
:- use_module(render, [exact_num_text/2 as num_text, exact_list_text/2 as list_text]).
:- use_module(motion).
:- use_module(ask).
:- use_module(planner).
:- use_module(relations).
:- use_module(memory).

:- meta_predicate pragma_set_line_reader(2).

:- dynamic
    option_/2,              % goals, quiet, port
    discourse_/1,           % the discourse state between lines
    reader_/1,              % how a question reads its answer
    start_world_/1,         % the world "reset the world" returns to
    word_def_/2,            % Noun, Definition: the nouns the user defined
    alias_/2,               % Name, Part: a part's old name after a rename
    words_loaded_/0,        % the words file was read
    pragma_failed_/1.       % why the last of Pragma's own goals failed

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Options and state
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  pragma_options(+Options) is det.
%
%   goals(Bool): print "goal: G" before each planner goal and "answer: "
%   before answers; quiet(Bool): hide the planner's own report; port(Atom):
%   the robot port "connect the robot" uses.
pragma_options(Os) :-
    must_be(list, Os),
    forall(member(O, Os),
           (   O =.. [K, V], memberchk(K, [goals, quiet, port, answers, trace])
           ->  retractall(option_(K, _)), assertz(option_(K, V))
           ;   domain_error(pragma_option, O)
           )).

option(K, V) :- ( option_(K, V0) -> V = V0 ; default_option(K, V) ).
default_option(goals, false).
default_option(quiet, false).
default_option(port, none).
default_option(answers, true).
default_option(trace, false).

%!  pragma_set_line_reader(:Reader) is det.
%
%   call(Reader, Prompt, Line) prints Prompt and reads one line as a
%   string, or unifies Line with end_of_file.
pragma_set_line_reader(R) :-
    retractall(reader_(_)), assertz(reader_(R)).

%!  pragma_line_reader(-Reader) is det.
%
%   The reader set by pragma_set_line_reader/1, or `none` (user_input is
%   read); the web view (web.pl) puts its own in front of it.
pragma_line_reader(R) :-
    (   reader_(R0) -> R = R0 ; R = none ).

read_answer_line(Prompt, Line) :-
    (   reader_(R) -> call(R, Prompt, Line)
    ;   format("~w", [Prompt]), flush_output,
        read_line_to_string(user_input, Line)
    ).

%!  pragma_world(+File) is semidet.
%
%   Loads a world file with the planner's initialize/1 (its report hidden
%   when quiet) and makes it the world "reset the world" returns to.
pragma_world(File) :-
    (   option(quiet, true)
    ->  with_output_to(string(Out), ( planner:initialize(File) -> Ok = true ; Ok = false )),
        ( Ok == true -> true ; format(user_error, "~s", [Out]), fail )
    ;   planner:initialize(File)
    ),
    current_world(W), pragma_set_start_world(W).

%!  pragma_set_start_world(+W) is det.  What "reset the world" restores.
pragma_set_start_world(W) :-
    retractall(start_world_(_)), assertz(start_world_(W)).

start_world(W) :-
    (   start_world_(W0) -> W = W0 ; world_initial(W) ).

discourse(D) :- ( discourse_(D0) -> D = D0 ; empty_discourse(D) ).
set_discourse(D) :- retractall(discourse_(_)), assertz(discourse_(D)).

%!  reset_world(-W) is semidet.
%
%   The world "reset the world" makes: the start world's parts.  Offline
%   its arm too; with the arm connected the arm stays where it really is,
%   and a part in the gripper stops the reset (it is really there).
reset_world(W) :-
    start_world(W0),
    (   planner:setting_value(connected, yes)
    ->  catch(planner:keep_real_arm(W0, builtin, W), planner_failure(Why, _), true),
        (   var(Why) -> true
        ;   current_world(w(_, _, Held)), Held \== nothing
        ->  format("The gripper is holding ~w; put it down before I reset the world.~n", [Held]),
            fail
        ;   format("I cannot reset the world: ~w.~n", [Why]),
            fail
        )
    ;   W = W0
    ).

%!  pragma_reset is det.  The start world again, and "it" forgotten, and
%   what was done (the event memory: rvg --reset starts every sentence
%   afresh).
pragma_reset :-
    ( reset_world(W) -> set_world(W) ; true ),
    retractall(planner:motionCommand(_,_,_)),
    memory_reset, retractall(event_focus_(_)),
    pragma_reset_discourse.

%!  pragma_reset_discourse is det.  Forget what "it" was.
pragma_reset_discourse :- retractall(discourse_(_)).

%   d(It, Chosen): It is the object "it" refers to (or none); Chosen the
%   answers already given to "which one?" questions in this request.
empty_discourse(d(none, [])).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Clauses: the CPSR frames split where a new clause starts
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  clauses(+Frames, -Clauses) is det.
%
%   A clause ends at an `and` frame (ANDCL: "and", ",", "then") and at an
%   `end` frame (a sentence's final "." or "?", so several sentences on
%   one line are several clauses).  Gapping ("put part1 on part2 and part5
%   on part6") is one CPSR clause whose second half repeats the verb; it
%   is split in items/2.
clauses(Frames, Clauses) :-
    split_frames(Frames, [], Clauses0),
    exclude(==([]), Clauses0, Clauses).

split_frames([], Cur, [C]) :- reverse(Cur, C).
split_frames([frame(R, _)|Fs], Cur, [C|Cs]) :-
    memberchk(R, [and, end]), !,
    reverse(Cur, C),
    split_frames(Fs, [], Cs).
split_frames([F|Fs], Cur, Cs) :-
    split_frames(Fs, [F|Cur], Cs).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Items: a clause's frames as a flat sequence of phrases
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   verb(Task, Token) prt(P) neg there q(Q) ving(Stem) np(Words)
%   conj prep(P) loc([X,Y,Z]) num(N) rel endrel pred(Attrs)
clause_items(Frames, Items) :-
    clause_items(Frames, false, Items).

clause_items([], _, []).
clause_items([frame(Role, Ws)|Fs], Q0, Items) :-
    frame_items_(Role, Ws, Q0, Q, Is),
    append(Is, Rest, Items),
    clause_items(Fs, Q, Rest).

frame_items_(act, Ws, true, true, Is) :- !,
    (   Ws = [w(_, Stem, _, _, _)|Ws1]
    ->  findall(prt(P), ( member(W, Ws1), W = w(_,_,_,'QPRT',_), word_attr(W, prt, P) ), Ps),
        Is = [ving(Stem)|Ps]
    ;   Is = []
    ).
frame_items_(sub, [W|_], Q, Q, [sub(C)]) :- !,        % "before you ...": the past
    ( word_attr(W, sub, C) -> true ; C = before ).
frame_items_(act, Ws, Q, Q, Is) :- !,
    foldl(act_word, Ws, Is, []).
frame_items_(q, Ws, _, true, [q(QW)|Is]) :- !,
    (   Ws = [W0|Rest], word_attr(W0, q, QW0) -> QW = QW0 ; QW = what, Rest = Ws ),
    exclude(copula_word, Rest, NPWs),
    (   member(w(_,_,_,'NOUN',_), NPWs) -> Is0 = [qnp(NPWs)] ; Is0 = [] ),
    (   member(W1, Ws), word_attr(W1, tense, past) -> Is = [past|Is0] ; Is = Is0 ).
frame_items_(np, Ws, Q, Q, Is) :- !, prt_items(Ws, Ps), Is = [np(Ws)|Ps].
frame_items_(pp, [W|_], Q, Q, [prep(P)]) :- !,
    ( word_attr(W, prep, P0) -> true ; P0 = at ),
    %   a command's "on top of" is "on"; a question's may mean "above"
    ( P0 == on_top_of, Q == false -> P = on ; P = P0 ).
frame_items_(can, _, Q, Q, [can]) :- !.
frame_items_(social, [W|_], Q, Q, [social(K)]) :- !, ( word_attr(W, social, K) -> true ; K = hello ).
frame_items_(loc, [w(Tok,_,_,_,_)|_], Q, Q, Is) :- !,
    (   coordinate(Tok, L) -> Is = [loc(L)] ; Is = [] ).
frame_items_(num, [W|_], Q, Q, Is) :- !,
    (   word_number(W, N) -> Is = [num(N)] ; Is = [] ).
frame_items_(conj, [W|_], Q, Q, [C]) :- !, ( word_attr(W, conj, or) -> C = conj_or ; C = conj ).
frame_items_(rel, _, Q, Q, [rel]) :- !.
frame_items_(relv, [w(_, Stem, _, _, _)|_], Q, Q, [relv(Stem)]) :- !.
frame_items_(reland, _, Q, Q, [reland]) :- !.
frame_items_(endrel, _, Q, Q, [endrel]) :- !.
frame_items_(neg, _, Q, Q, [neg]) :- !.
frame_items_(decl, _, _, true, [decl]) :- !.
frame_items_(claim, [W|_], _, true, Is) :- !,
    ( word_attr(W, claim, past) -> Is = [claim(past)] ; Is = [claim] ).
frame_items_(there, _, Q, Q, [there]) :- !.
frame_items_(pred, Ws, Q, Q, [pred(As)]) :- !,
    foldl(word_attrs_append, Ws, [], As).
frame_items_(_, Ws, Q, Q, Is) :- prt_items(Ws, Is).

/* Named helpers, not yall lambdas: a lambda is copied at every call (the
   planner's request path made 17 such copies a request; issue 11). */
copula_word(w(_,_,_,P,_)) :- memberchk(P, ['COP', 'ATTACH_Q']).
word_attrs_append(w(_,_,_,_,A), As0, As) :- append(As0, A, As).

act_word(w(Tok, _, _, 'VERB', As), [verb(T, Tok)|Is], Is) :- !,
    ( memberchk(task-T0, As) -> T = T0 ; T = none ).
act_word(W, [prt(P)|Is], Is) :- word_attr(W, prt, P), !.
act_word(_, Is, Is).

prt_items(Ws, Ps) :-
    findall(prt(P), ( member(W, Ws), W = w(_,_,_,'PRT',_), word_attr(W, prt, P) ), Ps).

word_attr(w(_, _, _, _, As), K, V) :- memberchk(K-V, As).

word_number(W, N) :-
    (   word_attr(W, value, V), atom_number(V, N0) -> N = N0
    ;   W = w(Tok, _, _, _, _), atom_number(Tok, N)
    ).

%!  coordinate(+Token, -Point) is semidet.
%
%   The tokenizer joins "8 0 0", "(8, 0, 0)" and "[8,0,0]" into the token
%   [8,0,0]; its numbers keep every digit typed.
coordinate(Tok, [X,Y,Z]) :-
    atom_codes(Tok, Cs),
    append([0'[|Body], [0']], Cs),
    split_string(Body, ",", " ", Parts),
    maplist(string_number, Parts, [X,Y,Z]).

string_number(S, N) :- number_string(N, S).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Noun phrases
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   np(Props, Mods): Props a list of det(D) colour(C) size(S) shape(S)
%   kind(K) name(N) called(N) pron(P) plural many text(T); Mods a list of
%   modifiers: rel(Prep, Target) with Target nps(NPs) or loc(P), or
%   relpred(Attrs) ("that is red").
np_words(Ws, np(Props, [])) :-
    once(np_props(Ws, false, Props0, Text)),      % (append/2 on an open tail)
    atomic_list_concat(Text, ' ', T),
    Props = [text(T)|Props0].

np_props([], _, [], []).
np_props([w(Tok, Stem, Suf, P, As)|Ws], Called, Props, Text) :-
    (   P == 'CALLED'
    ->  np_props(Ws, true, Props, Text)
    ;   P == 'NAME', memberchk(kind-file, As)
    ->  Props = [file(Tok), kind(file)|Ps], Text = [Tok|Ts],
        np_props(Ws, false, Ps, Ts)
    ;   P == 'NAME'
    ->  unquote(Tok, Name),
        (   Name \== Tok
        ->  Props = [file(Name)|Props1]     % a quoted name can name a file
        ;   Props = Props1
        ),
        (   Called == true
        ->  Props1 = [called(Name)|Ps], Text = Ts
        ;   Props1 = [name(Name)|Ps], Text = [Name|Ts]
        ),
        np_props(Ws, false, Ps, Ts)
    ;   P == 'NOUN', unquote(Tok, Noun), Noun \== Tok     % a "steeple": a noun being defined
    ->  Props = [noun(Noun), new_word, kind(part)|Ps], Text = [Noun|Ts],
        np_props(Ws, Called, Ps, Ts)
    ;   memberchk(P, ['DET', 'ADJ', 'NOUN', 'PRON'])
    ->  Text = [Tok|Ts],
        word_props(P, Stem, Suf, As, Props, Ps),
        np_props(Ws, Called, Ps, Ts)
    ;   np_props(Ws, Called, Props, Text)
    ).

word_props('PRON', _, _, As, [pron(P)|Ps], Ps) :- !,
    ( memberchk(pron-P0, As) -> P = P0 ; P = it ).
word_props('DET', _, _, As, [det(D)|Ps0], Ps) :- !,
    ( memberchk(det-D0, As) -> D = D0 ; D = the ),
    %   "three parts": a number word as a determiner counts
    (   memberchk(value-V, As), atom_number(V, K) -> Ps0 = [count(K)|Ps] ; Ps0 = Ps ).
word_props(Prod, Stem, Suf, As, Props, Ps) :-
    findall(Pr, ( member(K-V, As), attr_prop(K, V, Pr) ), Prs),
    (   Prod == 'NOUN', Suf == s -> Pl = [plural] ; Pl = [] ),
    (   Prod == 'NOUN' -> Nn = [noun(Stem)] ; Nn = [] ),
    append([Prs, Pl, Nn, Ps], Props).

attr_prop(colour, V, colour(V)).
attr_prop(size, V, size(V)).
attr_prop(shape, V, shape(V)).
attr_prop(kind, V, kind(V)).
attr_prop(q, many, many).
attr_prop(cmp, V, cmp(V)).
attr_prop(pron, V, pron(V)).
attr_prop(new, yes, new_word).
attr_prop(sup, V, sup(M, Dir)) :- superlative_word(V, M, Dir).

%   "the biggest": which measure, which end (relations.pl's measures).
superlative_word(biggest, size, max).
superlative_word(smallest, size, min).
superlative_word(tallest, height, max).
superlative_word(shortest, height, min).
superlative_word(widest, width, max).
superlative_word(narrowest, width, min).
superlative_word(longest, length, max).

%   'widget' and "a);x" are names; the quotes are not part of them.
unquote(Tok, Name) :-
    atom_codes(Tok, Cs),
    (   Cs = [Q|Rest], memberchk(Q, `'"`), append(Inner, [Q], Rest)
    ->  atom_codes(Name, Inner)
    ;   Name = Tok
    ).

np_prop(np(Ps, _), P) :- memberchk(P, Ps).
np_text(np(Ps, _), T) :- ( memberchk(text(T0), Ps) -> T = T0 ; T = '' ).
np_kind(NP, K) :- ( np_prop(NP, kind(K0)) -> K = K0 ; K = part ).
np_is_part(NP) :- np_kind(NP, K), memberchk(K, [part]).
np_add_mod(np(Ps, Ms0), M, np(Ps, Ms)) :- append(Ms0, [M], Ms).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The form of a clause
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   command(Task, Verb, Prts, Neg, Args): Args in order, each
%     obj(NPs)                 the verb's object(s), "A and B" a list
%     pp(Prep, nps(NPs))       a prepositional phrase with noun phrases
%     pp(Prep, loc(P)) pp(Prep, num(N)) pp(Prep, none)
%     loc(P) num(N)            a coordinate or number right after the verb
%   question(Q, QNP, Subj, Preds, Exist): Q what/where/which/how/is; QNP
%     the noun phrase after the question word ("which parts", "what
%     colour"); Subj the subject NP list or none; Preds a list of pred(As),
%     pp(Prep, Arg), ving(V, Obj); Exist true for "is there ...".
clause_form(Frames, Forms) :-
    clause_items(Frames, Items0),
    %   "do not ..." negates the command; a "not" after a copula (in a
    %   question or a relative clause) negates the predicate after it.
    leading_negs(Items0, Items10, Neg),
    exclude(==(prt(now)), Items10, Items1),          % "are there any steeples now?"
    (   memberchk(social(K), Items1)
    ->  Forms = [social(K)]
    ;   memberchk(conj_or, Items1),
        \+ ( member(np(Ws), Items1), member(w(_, _, _, _, As), Ws), memberchk(det-either, As) )
    ->  Forms = [refused('I can choose between parts only with "either ... or": "either a green cube or a pyramid".')]
    ;   Items1 = [can, decl|Rest], phrase(nps([S]), Rest, [ving(V)|Rest1])
    ->  ( phrase(nps(O), Rest1, _) -> true ; O = [] ),
        Forms = [general_can(S, V, O)]
    ;   Items1 = [decl|Rest]
    ->  phrase(nps(Subj), Rest, Rest1), Forms = [statement(Subj, Rest1)]
    ;   Items1 = [claim(past)|Rest]
    ->  phrase(nps([CNP|_]), Rest, Rest1), phrase(preds(Ps), Rest1), Forms = [claim_past(CNP, Ps)]
    ;   Items1 = [claim|Rest]
    ->  phrase(nps([CNP|_]), Rest, Rest1), phrase(preds(Ps), Rest1), Forms = [claim(CNP, Ps)]
    ;   memberchk(q(_), Items1)
    ->  question_form(Items1, F), Forms = [F]
    ;   selectchk(can, Items1, Items2)
    ->  command_forms(Items2, Neg, Fs), Forms = [capability(Fs)]
    ;   command_forms(Items1, Neg, Forms)
    ).

leading_negs([neg|Is0], Is, true) :- !, leading_negs(Is0, Is, _).
leading_negs(Is, Is, false).

command_forms(Items, Neg, Forms) :-
    partition(verb_or_particle, Items, VIs, Rest),
    (   member(verb(T, V), VIs) -> true ; T = none, V = '' ),
    findall(P, member(prt(P), VIs), Prts),
    phrase(args(Args), Rest),
    gap_split(Args, Argss),
    maplist(command_form(T, V, Prts, Neg), Argss, Forms).

verb_or_particle(verb(_,_)).
verb_or_particle(prt(_)).

command_form(T, V, Prts, Neg, As, command(T, V, Prts, Neg, As)).

%   A clause whose PP object list "B and C" is followed by another PP is
%   gapping: "put A on B and C on D" is "put A on B" and "put C on D".
gap_split(Args, [Args1|Rest]) :-
    append(Pre, [pp(P, nps([B,C|Cs]))|Post], Args),
    Post = [pp(_, _)|_], !,
    append(Pre, [pp(P, nps([B]))], Args1),
    gap_split([obj([C|Cs])|Post], Rest).
gap_split(Args, [Args]).

args([A|As]) --> an_arg(A), !, args(As).
args([]) --> [].
args([]) --> [_], args(_).              % a stray item: ignored

an_arg(obj(NPs)) --> nps(NPs).
an_arg(pp(P, Obj)) --> [prep(P)], pp_object(Obj).
an_arg(loc(L)) --> [loc(L)].
an_arg(num(N)) --> [num(N)].

pp_object(nps(NPs)) --> nps(NPs), !.
pp_object(loc(L)) --> [loc(L)], !.
pp_object(num(N)) --> [num(N)], !.
pp_object(none) --> [].

nps([NP|NPs]) -->
    [np(Ws)], { np_words(Ws, NP0) },
    rel_clause(NP0, NP),
    (   [conj] -> nps(NPs)
    ;   { np_prop(NP, det(either)) }, [conj_or] -> nps(NPs)   % "either A or B"
    ;   { NPs = [] }
    ).

rel_clause(NP0, NP) -->
    [rel], !, rel_body(NP0, NP1), ( [endrel] -> [] ; [] ), { NP = NP1 }.
rel_clause(NP, NP) --> [].

rel_body(NP0, NP) --> [neg], rel_mod(M), !, { np_add_mod(NP0, not(M), NP1) }, rel_more(NP1, NP).
rel_body(NP0, NP) --> rel_mod(M), !, { np_add_mod(NP0, M, NP1) }, rel_more(NP1, NP).
rel_body(NP, NP) --> [].

%   "... but is not as wide as ...": more predicates of the same clause
rel_more(NP0, NP) --> [reland], !, rel_body(NP0, NP).
rel_more(NP, NP) --> [].

rel_mod(relpred(As)) --> [pred(As)].
rel_mod(rel(P, Obj)) --> [prep(P)], pp_object(Obj).
rel_mod(rel(V, nps(O))) --> [relv(V)], nps(O).     % "which supports a pyramid"

question_form(Items, question(Q, QNP, Subj, Preds, Exist)) :-
    Items = [q(Q)|Rest0],
    (   Rest0 = [qnp(Ws)|Rest1]
    ->  np_words(Ws, QNP), Rest2 = Rest1
    ;   QNP = none, Rest2 = Rest0
    ),
    (   select(there, Rest2, Rest3) -> Exist = true ; Exist = false, Rest3 = Rest2 ),
    (   phrase(nps(S), Rest3, Rest4) -> Subj = S ; Subj = none, Rest4 = Rest3 ),
    phrase(preds(Preds), Rest4).

preds([not(P)|Ps]) --> [neg], pred(P), !, preds(Ps).
preds([P|Ps]) --> pred(P), !, preds(Ps).
preds(Ps) --> [_], !, preds(Ps).
preds([]) --> [].

pred(pred(As)) --> [pred(As)].
pred(pp(P, O)) --> [prep(P)], pp_object(O).
pred(ving(V, O)) --> [ving(V)], ( nps(O0) -> { O = O0 } ; { O = none } ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Denote: noun phrases to objects of the world
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  part_support(+W, +Name, -Support) is det.
%
%   in_gripper, on_table, on(Other) or air: what holds Name up, by the
%   planner's own geometry (rotation included).
part_support(W, N, S) :-
    (   world_held(W, N) -> S = in_gripper
    ;   world_object(W, N, [_,_,Z], _, _), same_number(Z, 0) -> S = on_table
    ;   world_rests_on(W, N, B) -> S = on(B)
    ;   S = air
    ).

support_text(in_gripper, 'in the gripper').
support_text(on_table, 'on the table').
support_text(on(B), T) :- format(atom(T), "on ~w", [B]).
support_text(air, 'in the air').

on_table(W, N) :- part_support(W, N, on_table).

%   rel_holds(+W, +Prep, +A, +B): A stands in relation Prep to B.
rel_holds(W, on, A, B) :- \+ world_held(W, A), world_rests_on(W, A, B).
rel_holds(W, under, A, B) :- \+ world_held(W, B), world_rests_on(W, B, A).
rel_holds(W, P, A, B) :- memberchk(P, [at, in, with]), rel_holds(W, on, A, B).
rel_holds(W, P, A, B) :- memberchk(P, [support, contain]), rel_holds(W, under, A, B).
rel_holds(W, P, A, B) :- relation_word(P), relation_holds(W, P, A, B).

%   Places and comparisons (relations.pl) that a preposition names.
relation_word(P) :- ( place_relation(P) -> true ; pile_relation(P) -> true ; comparison(P, _, _) -> true ).

at_point(W, N, P) :- world_object(W, N, L, _, _), same_point(L, P).

attr_value(W, N, K, V) :- world_object_attrs(W, N, As), memberchk(K-V, As).

%!  np_matches(+W, +NP, +Name, +Depth) is semidet.
np_matches(W, NP, N, Depth) :-
    world_object(W, N, _, _, _),
    (   np_prop(NP, name(Nm0)) -> name_part(W, Nm0, Nm), N == Nm ; np_is_part(NP) ),
    (   np_prop(NP, noun(S)), defined_noun(S, _, Def)
    ->  Def = like(DNP), Depth < 4, D1 is Depth + 1, np_matches(W, DNP, N, D1)
    ;   true
    ),
    forall(( member(K, [colour, size, shape]), P =.. [K, V], np_prop(NP, P) ),
           attr_value(W, N, K, V)),
    block_shape(W, NP, N),
    NP = np(_, Mods),
    forall(member(M, Mods), mod_holds(W, M, N, Depth)).

%   "block" (as SHRDLU uses it): a part with flat faces, so a cube or a
%   block, or a part of no shape -- not a pyramid, not the box.
block_shape(W, NP, N) :-
    (   np_prop(NP, noun(block)), attr_value(W, N, shape, S), memberchk(S, [pyramid, box])
    ->  fail
    ;   true
    ).

mod_holds(W, not(M), N, Depth) :- !, \+ mod_holds(W, M, N, Depth).
mod_holds(W, relpred(As), N, _) :-
    forall(( member(K-V, As), memberchk(K, [colour, size, shape]) ), attr_value(W, N, K, V)).
mod_holds(W, rel(_, loc(P)), N, _) :- at_point(W, N, P).
mod_holds(_, rel(_, none), _, _).
mod_holds(_, rel(_, num(_)), _, _) :- fail.
mod_holds(W, rel(Prep, nps([T|_])), N, _) :-
    np_prop(T, pron(supporter)), !,               % "the thing that supports it"
    part_support(W, N, S),
    (   S = on(B) -> rel_holds(W, Prep, N, B)
    ;   S == on_table -> comparison(Prep, _, <)     % the table is bigger every way
    ).
mod_holds(W, rel(Prep, nps([T|_])), N, Depth) :-
    Depth < 4, quantified(T, all), np_is_part(T), \+ np_prop(T, pron(_)), !,
    D1 is Depth + 1,                              % "bigger than every pyramid"
    np_candidates(W, T, D1, Bs0), exclude(==(N), Bs0, Bs),
    Bs = [_|_], forall(member(B, Bs), rel_holds(W, Prep, N, B)).
mod_holds(W, rel(Prep, nps([T|_])), N, Depth) :-
    Depth < 4,
    (   np_kind(T, table)
    ->  Prep \== under, on_table(W, N)
    ;   D1 is Depth + 1,
        target_candidates(W, T, D1, Bs),
        member(B, Bs), rel_holds(W, Prep, N, B), !
    ).

%   A relation's target: "the one you are holding" (and the other
%   pronouns that name parts) as denote/4 reads it, else the phrase's parts.
target_candidates(W, T, Depth, Bs) :-
    (   np_prop(T, pron(P)), memberchk(P, [held, any, nothing, told_fetch])
    ->  denote(W, d(none, []), T, Ref),
        ( Ref = one(B) -> Bs = [B] ; Ref = set(Bs0) -> Bs = Bs0 ; Bs = [] )
    ;   np_candidates(W, T, Depth, Bs)
    ).

np_candidates(W, NP, Depth, Ns) :-
    world_objects(W, All),
    include(np_matches_(W, NP, Depth), All, Ns0),
    (   np_prop(NP, sup(M, Dir)) -> superlative(W, M, Dir, Ns0, Ns) ; Ns = Ns0 ).

np_matches_(W, NP, Depth, N) :- np_matches(W, NP, N, Depth).
in_world(W, N) :- world_object(W, N, _, _, _).
mods_hold(W, Mods, N) :- forall(member(M, Mods), mod_holds(W, M, N, 0)).

%!  denote(+W, +D, +NP, -Ref) is det.
%
%   Ref is one(Name), set(Names), special(Kind) or a problem:
%   no_it, create(Name), none(Text), which(Text, Names), not_rel(...).
denote(W, d(It, Chosen), NP, Ref) :-
    (   np_prop(NP, pron(it))
    ->  (   it_name(It, N), world_object(W, N, _, _, _) -> Ref = one(N)
        ;   It = set(Ns0), include(in_world(W), Ns0, Ns), Ns = [_, _|_]
        ->  (   member(N, Chosen), memberchk(N, Ns) -> Ref = one(N)
            ;   Ref = which(part, Ns)      % "it" after an answer naming several: which?
            )
        ;   Ref = no_it
        )
    ;   np_prop(NP, pron(them))
    ->  (   It = set(Ns0), include(in_world(W), Ns0, Ns), Ns \== []
        ->  Ref = set(Ns)
        ;   Ref = no_them
        )
    ;   np_prop(NP, pron(any))              % "anything which supports a pyramid"
    ->  world_objects(W, Ns0), NP = np(_, Mods),
        include(mods_hold(W, Mods), Ns0, Ns),
        Ref = set(Ns)
    ;   np_prop(NP, pron(nothing))
    ->  Ref = set([])
    ;   np_prop(NP, pron(held))
    ->  world_held(W, H), ( H == nothing -> Ref = not_holding ; Ref = one(H) )
    ;   np_prop(NP, pron(told_fetch))
    ->  (   memory_requests(Rs), reverse(Rs, Rs1), member(R, Rs1),
            memory_node(R, request(_, _, Gs)), memberchk(fetch(P0), Gs), !,
            ( alias_(P0, P) -> true ; P = P0 ), world_object(W, P, _, _, _)
        ->  Ref = one(P)
        ;   Ref = error('You have not told me to pick anything up.')
        )
    ;   np_prop(NP, pron(P))
    ->  Ref = special(P)
    ;   \+ np_is_part(NP)
    ->  np_kind(NP, K), Ref = special(K)
    ;   np_candidates(W, NP, 0, Ns0),
        compared(W, It, NP, Ns0, Ns),
        (   np_prop(NP, det(that)), it_name(It, N), memberchk(N, Ns)
        ->  Ref = one(N)                    % "that cube": the one spoken of
        ;   denote_(W, NP, Ns, Chosen, Ref)
        )
    ).

%   "a bigger one": bigger than the part last spoken of ("it"), or else
%   than the part in the gripper; with neither, refused.
compared(W, It, NP, Ns0, Ns) :-
    (   np_prop(NP, cmp(Rel))
    ->  world_held(W, H),
        (   it_name(It, N), world_object(W, N, _, _, _) -> Ref = N
        ;   H \== nothing -> Ref = H
        ;   relation_text(Rel, RT), atomic_list_concat([Cmp|_], ' ', RT),
            upcase_first(Cmp, C), refuse('~w than what? Say, for example, "a part ~w part1".', [C, RT])
        ),
        include(holds_with(W, Rel, Ref), Ns0, Ns)
    ;   Ns = Ns0
    ).

holds_with(W, Rel, Ref, N) :- relation_holds(W, Rel, N, Ref).

denote_(W, NP, [], _, Ref) :- !,
    (   np_prop(NP, noun(S)), defined_noun(S, S1, stack(_))
    ->  format(atom(T), "A ~w is a stack of parts, not one part: say which parts, or \"build a ~w\".", [S1, S1]),
        Ref = error(T)
    ;   np_prop(NP, name(N)), \+ world_object(W, N, _, _, _)
    ->  Ref = create(N)
    ;   np_prop(NP, name(N)), NP = np(_, [M|_])
    ->  mod_text(M, MT), Ref = not_rel(N, MT)
    ;   np_description(NP, T), Ref = none(T)
    ).
denote_(_, NP, Ns, _, Ref) :- np_prop(NP, det(both)), !,
    (   Ns = [_, _] -> Ref = set(Ns) ; np_head_text(NP, T), Ref = not_both(T, Ns) ).
denote_(_, NP, Ns, _, set(Ns)) :-
    ( np_prop(NP, plural) ; np_prop(NP, many) ; quantified(NP, _) ), !.
denote_(_, _, [N], _, one(N)) :- !.
denote_(_, NP, [N|_], _, one(N)) :- np_prop(NP, det(a)), !.
denote_(_, _, Ns, Chosen, one(N)) :- member(N, Chosen), memberchk(N, Ns), !.
denote_(_, NP, Ns, _, which(T, Ns)) :- np_head_text(NP, T).

%   The quantifier of a noun phrase: all (all, every, each, both), some
%   (at least one of, any-thing), none (none of, no, nothing).
quantified(NP, Q) :-
    (   np_prop(NP, det(D)), memberchk(D-Q, [all-all, both-all, some-some, none-none]) -> true
    ;   np_prop(NP, pron(any)) -> Q = some
    ;   np_prop(NP, pron(nothing)) -> Q = none
    ).

np_head_text(NP, T) :-
    np_text(NP, T0), atomic_list_concat(Ws0, ' ', T0),
    ( Ws0 = [the|Ws] -> true ; Ws = Ws0 ),
    atomic_list_concat(Ws, ' ', T).

np_description(NP, T) :-
    np_head_text(NP, H0),
    atomic_list_concat(Ws0, ' ', H0),
    ( Ws0 = [a|Ws] -> true ; Ws0 = [an|Ws] -> true ; Ws = Ws0 ),
    atomic_list_concat(Ws, ' ', H),
    NP = np(_, Mods),
    maplist(mod_text, Mods, MTs),
    atomic_list_concat([H|MTs], ' ', T).

mod_text(not(relpred(As)), X) :- !,
    mod_text(relpred(As), X0), atomic_list_concat([that, is|Vs], ' ', X0),
    atomic_list_concat([that, is, not|Vs], ' ', X).
mod_text(not(M), X) :- !, mod_text(M, X0), atom_concat('not ', X0, X).
mod_text(rel(V, nps([T|_])), X) :- memberchk(V, [support, contain]), !,
    np_text(T, TT), format(atom(X), "which ~ws ~w", [V, TT]).
mod_text(rel(P, nps([T|_])), X) :- !,
    np_text(T, TT), ( relation_text(P, PT) -> true ; PT = P ), format(atom(X), "~w ~w", [PT, TT]).
mod_text(rel(P, loc(L)), X) :- !, list_text(L, LT), format(atom(X), "~w ~w", [P, LT]).
mod_text(relpred(As), X) :- !,
    findall(V, ( member(K-V, As), memberchk(K, [colour, size, shape]) ), Vs),
    atomic_list_concat([that, is|Vs], ' ', X).
mod_text(_, '').

%!  one_part(+W, +D, +NP, -Name, -Problem) is det.
%   Name is the one part NP denotes, or Problem an outcome explaining why not.
one_part(W, D, NP, Name, Problem) :-
    denote(W, D, NP, Ref),
    ref_one(Ref, Name, Problem).

ref_one(one(N), N, none) :- !.
ref_one(set([N]), N, none) :- !.
ref_one(set(_), _, error('I can only do that with one part at a time.')) :- !.
ref_one(special(K), _, error(T)) :- !,
    format(atom(T), "I can only do that with a part, not the ~w.", [K]).
ref_one(no_it, _, error('I don''t know what "it" refers to.')) :- !.
ref_one(not_holding, _, error('I am not holding anything.')) :- !.
ref_one(no_them, _, error('I don''t know what "them" refers to.')) :- !.
ref_one(error(T), _, error(T)) :- !.
ref_one(not_both(_, Ns), _, error(M)) :- !,
    (   Ns == [] -> M = 'There are none of them, not two.'
    ;   length(Ns, K), number_text(K, KT), names_text(Ns, ' and ', NT),
        format(atom(M), "There are ~w of them, not two: ~w.", [KT, NT])
    ).
ref_one(create(N), _, ask(create(N))) :- !.
ref_one(none(T), _, error(M)) :- !, format(atom(M), "I don't see any ~w.", [T]).
ref_one(not_rel(N, MT), _, error(M)) :- !, format(atom(M), "~w is not ~w.", [N, MT]).
ref_one(which(T, Ns), _, ask(which(T, Ns))).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Interpret: one clause, one world, one discourse
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  interpret(+Clause, +W, +D0, -D, -Outcome) is det.
%
%   Clause is a list of CPSR frames.  Outcome is one of
%     goals(Goals)             planner goals to run, in order
%     answer(Text)             the answer to a question
%     answer(recall(Form))     a question about the past, answered from
%                              the event memory when the line is
%                              performed (recall_text/2)
%     seq(Outcomes)            several, in order (undo: its goals, then
%                              what it did)
%     ask(which(Text, Names))  a definite phrase fits several parts
%     ask(create(Name))        a name that is not in the world
%     error(Text)              cannot be done, and why
%     quit
%   D is D0 with "it" moved to the clause's focus.  Pure but for undo
%   ("undo that", "put part1 back"), which reads the event memory.
interpret(Clause, W, D0, D, Outcome) :-
    (   odd_question(Clause, T)
    ->  D1 = D0, Outcome1 = error(T)
    ;   past_clause(Clause, W, D0, D1, Outcome1)       % questions about the past, undo
    ->  true
    ;   clause_form(Clause, Forms)
    ->  once(interpret_forms(Forms, W, D0, D1, Outcome1))
    ;   D1 = D0, Outcome1 = error('I don''t understand.')
    ),
    D = D1,
    assumption_notice(Clause, D0, Outcome1, Outcome).

%   "put part1 on part3. pick it up": "it" is part1 by the rule (the
%   focus), but part3 was named too, so the answer says what was assumed
%   -- unless the clause itself names the other part ("... and glue it to
%   part3").
assumption_notice(Clause, d(guess(N, Others), _), Out0, Out) :-
    \+ Out0 = error(_), \+ Out0 = ask(_), \+ Out0 = answer(_),   % commands only
    member(frame(_, Ws), Clause), member(w(_, _, _, 'PRON', As), Ws), memberchk(pron-it, As), !,
    outcome_parts(Out0, Named),
    subtract(Others, Named, Rest),
    (   Rest == [] -> Out = Out0
    ;   format(atom(T), "By \"it\" I assume you mean ~w.", [N]),
        Out = seq([answer(T), Out0])
    ).
assumption_notice(_, _, Out, Out).

%   The parts a clause's goals name (every atom argument: part names).
outcome_parts(goals(Gs), Ps) :- !,
    findall(P, ( member(G, Gs), compound(G), arg(_, G, P), atom(P) ), Ps).
outcome_parts(seq(Os), Ps) :- !, foldl([O, P0, P1]>>( outcome_parts(O, Q), append(P0, Q, P1) ), Os, [], Ps).
outcome_parts(_, []).

%   What "it" names in the discourse (none, a part, or a part guessed).
it_name(It, N) :- ( It = guess(N0, _) -> N = N0 ; atom(It), It \== none -> N = It ).

interpret_forms([F], W, D0, D, Out) :- !,
    form_outcome(F, W, D0, Out0, Focus),
    focus_discourse(Out0, Focus, D0, D),
    Out = Out0.
interpret_forms(Fs, W, D0, D, Out) :-        % gapping: one goal list
    interpret_gapped(Fs, W, D0, D, [], Out).

interpret_gapped([], _, D, D, Gs, goals(Gs)).
interpret_gapped([F|Fs], W, D0, D, Gs0, Out) :-
    form_outcome(F, W, D0, O, Focus),
    (   O = goals(Gs1)
    ->  focus_discourse(O, Focus, D0, D1),
        append(Gs0, Gs1, Gs2),
        interpret_gapped(Fs, W, D1, D, Gs2, Out)
    ;   D = D0, Out = O
    ).

focus_discourse(Out, Focus, d(It0, C), d(It, C)) :-
    (   Out = ask(_) -> It = It0
    ;   Out = error(_) -> It = It0
    ;   Focus == keep -> It = It0
    ;   atom(Focus), outcome_parts(Out, Ps), exclude(==(Focus), Ps, Others0),
        sort(Others0, Others), Others \== []
    ->  It = guess(Focus, Others)
    ;   It = Focus
    ).

form_outcome(social(K), _, _, answer(T), keep) :- !, social_answer(K, T).
form_outcome(refused(T), _, _, error(T), keep) :- !.
form_outcome(general_can(S, V, O), W, _, answer(T), keep) :- !,
    catch(general_can(S, V, O, W, T), stop(error(T)), true).
form_outcome(statement(Subj, Rest), W, D, Out, Focus) :- !,
    catch(statement(Subj, Rest, W, D, Out, Focus), stop(Out0), ( Out = Out0, Focus = keep )).
form_outcome(claim_past(NP, Preds), _, D, answer(T), Focus) :- !,
    %   "then": the world before the event in focus (what the last
    %   question about the past was about), or before the last request
    catch(( focus_node(N), memory_world_before(N, W0),
            claim_answer(NP, Preds, W0, D, T0, Focus),
            past_tense(T0, T) ), stop(error(T)), Focus = keep).
form_outcome(claim(NP, Preds), W, D, answer(T), Focus) :- !,
    catch(claim_answer(NP, Preds, W, D, T, Focus), stop(error(T)), Focus = keep).
form_outcome(capability(Fs), W, D0, Out, Focus) :- !,
    interpret_forms(Fs, W, D0, d(Focus, _), Out0),
    (   Out0 = goals(Gs) -> capability_answer(Gs, W, T), Out = answer(T)
    ;   Out0 = seq(Outs), last(Outs, goals(Gs)) -> capability_answer(Gs, W, T), Out = answer(T)
    ;   Out0 = error(E) -> format(atom(T), "No. ~w", [E]), Out = answer(T)
    ;   Out = Out0                         % a question back first
    ).
form_outcome(question(Q, QNP, S, Ps, E), W, D, Out, Focus) :-
    on_top_of_reading(question(Q, QNP, S, Ps, E), W, D, Out0, Focus0), !,
    Out = Out0, ( var(Focus0) -> Focus = keep ; Focus = Focus0 ).
form_outcome(question(Q, QNP, S, Ps, E), W, D, Out, Focus) :- !,
    catch(answer_question(Q, QNP, S, Ps, E, W, D, Out, Focus), stop(Out0),
          ( Out = Out0, Focus = keep )).
form_outcome(command(T, V, Prts, Neg, Args), W, D, Out, Focus) :-
    catch(command(T, V, Prts, Neg, Args, W, D, Out1, Focus1), stop(Out0),
          ( Out1 = Out0, Focus1 = keep )),
    (   pyramid_refusal(W, Out1, E) -> Out = error(E), Focus = keep ; Out = Out1, Focus = Focus1 ).

social_answer(thanks, 'You''re welcome!').
social_answer(hello, 'Hello. What shall I do?').

%   "can you pick up part3?": the goals rehearsed against W (no arm, no
%   report), yes or no with the planner's reason; nothing is done.
capability_answer(Gs, W, T) :-
    current_world(W0),
    setup_call_cleanup(
        set_world(W),
        catch(( rehearse_goals(Gs, 1, yes, _) -> Ok = true ; Ok = false ), refused(_), Ok = false),
        set_world(W0)),
    (   Ok == true
    ->  T = 'Yes, I can.'
    ;   ( planner:last_failure(R) -> reason_text(R, RT) ; RT = 'it could not be done' ),
        (   Gs = [G] -> goal_english(G, E), format(atom(T), "No, I cannot ~w: ~w.", [E, RT])
        ;   format(atom(T), "No, I cannot do that: ~w.", [RT])
        )
    ).

%   "can the table pick up blocks?", "can a pyramid support a pyramid?",
%   "can a pyramid be supported by a block?": what kinds of things can do,
%   by the cell's rules: only the arm moves parts, and nothing stays on a
%   pyramid (its point), while anything stays on a flat top.  About the
%   kinds the phrases name (every part they fit), not one part.
general_can(S, V, O, W, T) :-
    (   memberchk(V, [pick, lift, grab, take, fetch, get, hold, grasp, grip, move, put, place,
                      set, bring, carry, stack, pile, build, assemble, remove, release, drop,
                      rotate, turn, open, close])
    ->  (   memberchk_kind(S, [arm, gripper]) -> T = 'Yes.'
        ;   T = 'No: only my gripper moves parts.'
        )
    ;   memberchk(V, [support, be_supported_by, be_put_on, be_stacked_on]), O = [ONP|_]
    ->  (   V == support -> Below = S, Above = ONP ; Below = ONP, Above = S ),
        (   \+ np_is_part(Below) -> ( memberchk_kind(Below, [table]) -> T = 'Yes.' ; T = 'I don''t know.' )
        ;   \+ np_is_part(Above) -> T = 'I don''t know.'
        ;   np_candidates(W, Below, 0, Bs), np_candidates(W, Above, 0, As),
            (   Bs == [] -> np_description(Below, BT), format(atom(T), "I don't know: I see no ~w.", [BT])
            ;   As == [] -> np_description(Above, AT), format(atom(T), "I don't know: I see no ~w.", [AT])
            ;   exclude([N]>>attr_value(W, N, shape, pyramid), Bs, []) -> T = 'No: nothing stays on a pyramid.'
            ;   T = 'Yes.'
            )
        )
    ;   T = 'I don''t know.'
    ).

%   "how many things are on top of part3?": directly on, or anywhere up
%   its pile?  When the two readings answer differently and the user has
%   not chosen, the question back asks (numbered); otherwise the
%   question is answered with the reading chosen, or either.
on_top_of_reading(Form, W, D, Out, Focus) :-
    (   sub_term(pp(on_top_of, Obj), Form) -> true ; sub_term(rel(on_top_of, Obj), Form) ), !,
    D = d(_, Chosen),
    (   memberchk(reading(on_top_of, R), Chosen)
    ->  replace_prep(on_top_of, R, Form, F1), form_outcome(F1, W, D, Out, Focus)
    ;   Obj = nps([NP|_]), np_is_part(NP), np_candidates(W, NP, 0, Bs),
        world_objects(W, All),
        member(B, Bs), member(X, All), rel_holds(W, above, X, B), \+ rel_holds(W, on, X, B)
    ->  pp_target_text(Obj, TT),            % some part is above one, not on it
        format(atom(Ph), "on top of ~w", [TT]),
        Out = ask(reading(on_top_of, Ph))
    ;   replace_prep(on_top_of, on, Form, F1), form_outcome(F1, W, D, Out, Focus)
    ).

replace_prep(P0, P, T0, T) :-
    (   T0 == P0 -> T = P
    ;   compound(T0) -> T0 =.. [F|As0], maplist(replace_prep(P0, P), As0, As), T =.. [F|As]
    ;   T = T0
    ).

%   Problems stop interpretation: the outcome is the problem.
stop(Out) :- throw(stop(Out)).
refuse(T) :- stop(error(T)).
refuse(F, As) :- format(atom(T), F, As), refuse(T).

part(W, D, NP, N) :-
    one_part(W, D, NP, N0, P),
    (   P == none -> N = N0 ; stop(P) ).

%   The objects of the verb, as noun phrases; the first, or none.
objects(Args, NPs) :- ( memberchk(obj(NPs0), Args) -> NPs = NPs0 ; NPs = [] ).
first_object(Args, NP) :- objects(Args, [NP|_]).

pps(Args, PPs) :- include(is_pp, Args, PPs0), fold_top_of(PPs0, PPs).

is_pp(pp(_, _)).

%   "to the top of X" is "on X".
fold_top_of([pp(_, nps([T])), pp(of, O)|Ps], [pp(on, O)|Rs]) :-
    np_kind(T, top), !, fold_top_of(Ps, Rs).
fold_top_of([P|Ps], [P|Rs]) :- !, fold_top_of(Ps, Rs).
fold_top_of([], []).

arg_loc(Args, L) :- memberchk(loc(L), Args).
arg_num(Args, N) :- memberchk(num(N), Args).

pp_with(PPs, Preps, pp(P, O)) :- member(pp(P, O), PPs), memberchk(P, Preps), !.

%!  command(+Task, +Verb, +Prts, +Neg, +Args, +W, +D, -Outcome, -Focus)
command(quit, _, _, _, _, _, _, quit, keep) :- !.
command(help, _, _, _, Args, _, _, goals([english_help(Topic)]), keep) :- !,
    (   first_object(Args, NP), np_kind(NP, prolog) -> Topic = prolog
    ;   Topic = english
    ).
command(initialize, _, _, _, _, _, _, goals([reset_world]), none) :- !.
command(name, _, _, _, Args, W, D, goals([rename(A, N)]), N) :- !,
    (   Args = [obj([NP]), obj([NNP])], np_prop(NNP, name(N))
    ->  part(W, D, NP, A)
    ;   refuse('Say which part and its new name: "call the biggest block superblock".')
    ).
command(build, _, _, _, Args, W, d(It, _), Out, keep) :- !,
    (   first_object(Args, NP) -> true ; refuse('Build what?') ),
    (   np_prop(NP, noun(S0)), defined_noun(S0, S, Def) -> true
    ;   np_text(NP, T0), memberchk(T0, [one, 'a one', 'another one']), It = kind(S), word_def_(S, Def) -> true
    ;   refuse('I can build what you define first, for example "a tower is a stack of three parts".')
    ),
    build_goals(W, S, Def, Out).
command(save, _, _, false, Args, _, _, goals([save_words]), keep) :-
    first_object(Args, NP), np_kind(NP, words), !.
command(T, _, _, false, Args, _, _, Out, keep) :-
    memberchk(T, [show, draw, save]),
    pps(Args, PPs), member(pp(P, nps([NP|_])), PPs), memberchk(P, [in, to, as]),
    np_prop(NP, file(F)), !,
    picture_goal(T, Args, F, Out).
command(draw, _, _, _, _, _, _, _, _) :- !,
    refuse('Where shall I draw it? Say, for example, "draw the world in cell.svg".').
command(show, _, _, _, Args, W, D, Out, Focus) :- !,
    (   \+ first_object(Args, _) -> Out = goals([show_world]), Focus = keep
    ;   first_object(Args, NP),
        ( np_kind(NP, world) ; np_kind(NP, moves) ; np_prop(NP, plural), np_is_part(NP) )
    ->  Out = goals([show_world]), Focus = keep
    ;   first_object(Args, NP), part(W, D, NP, N),
        describe(W, N, T), Out = answer(T), Focus = N
    ).
command(T, _, _, Neg, _, _, _, goals([G]), keep) :-
    memberchk(T-F, [save-saveMoves, trace-traceMoves]), !,
    ( Neg == true -> V = no ; V = yes ), G =.. [F, V].
command(T, _, _, Neg, _, _, _, goals(Gs), keep) :-
    memberchk(T, [connect, disconnect]), !,
    (   T == connect, Neg == false
    ->  option(port, P),
        ( P == none -> Gs = [connected(yes)] ; Gs = [robotPort(P), connected(yes)] )
    ;   Gs = [connected(no)]
    ).
command(_, _, _, true, _, _, _, _, _) :- !,
    refuse('I can only be told not to save or trace the moves.').
command(T, _, Prts, _, Args, _, _, goals([depart]), keep) :-
    (   T == depart
    ;   T == move, memberchk(up, Prts), pps(Args, []),
        ( \+ first_object(Args, _) ; first_object(Args, NP), memberchk_kind(NP, [arm, gripper]) )
    ), !.
command(set, _, _, _, Args, _, _, goals([speed(N)]), keep) :-
    first_object(Args, NP), np_kind(NP, speed), !,
    pps(Args, PPs),
    (   pp_with(PPs, [to, at], pp(_, num(V))) -> true
    ;   arg_num(Args, V) -> true
    ;   V = -1
    ),
    (   integer_value(V, N), between(0, 15, N) -> true
    ;   refuse('The speed must be a whole number from 0 to 15.')
    ).
command(rotate, _, _, _, Args, _, _, goals([rotateGripper(N)]), keep) :- !,
    pps(Args, PPs),
    (   arg_num(Args, N0) -> true
    ;   pp_with(PPs, [by, to], pp(_, num(N0))) -> true
    ;   refuse('Rotate the gripper by how many degrees?')
    ),
    tidy_number(N0, N).
command(T, _, _, _, Args, _, _, goals([unGrip]), keep) :-
    memberchk(T, [open, release]), !,
    (   T == open, first_object(Args, NP), \+ np_kind(NP, gripper)
    ->  refuse('I can only open the gripper.')
    ;   true
    ).
command(T, _, _, _, Args, _, _, goals([grip]), keep) :-
    (   T == close
    ;   T == grip, ( \+ first_object(Args, _) ; first_object(Args, NP), np_kind(NP, gripper) )
    ), !,
    (   first_object(Args, NP1), \+ np_kind(NP1, gripper)
    ->  refuse('I can only close the gripper.')
    ;   true
    ).
command(grip, V, Prts, Neg, Args, W, D, Out, Focus) :- !,
    command(fetch, V, Prts, Neg, Args, W, D, Out, Focus).
command(T, _, _, _, Args, W, D, goals([G]), keep) :-
    (   T == approach
    ;   T == move, ( \+ first_object(Args, _) ; first_object(Args, NP), memberchk_kind(NP, [arm, gripper]) )
    ), !,
    pps(Args, PPs),
    (   arg_loc(Args, L) -> true
    ;   pp_with(PPs, [to, at, on, above], PP) -> pp_point(W, D, PP, L)
    ;   T == approach, first_object(Args, NP2), np_is_part(NP2)
    ->  part(W, D, NP2, N), world_object(W, N, L, _, _)
    ;   refuse('Where to?')
    ),
    ( T == move -> G = moveArm(L) ; G = approach(L) ).
command(remove, _, _, _, Args, W, D, goals(Gs), none) :- !,
    objects(Args, NPs),
    (   NPs == [] -> refuse('Remove what?') ; true ),
    parts(W, D, NPs, Ns),
    maplist([N, remove(N)]>>true, Ns, Gs).
command(insert, _, _, _, Args, W, _, goals(Gs), Name) :- !,
    (   first_object(Args, NP) -> true ; refuse('Insert what?') ),
    (   np_prop(NP, called(Name0)) -> true
    ;   np_prop(NP, name(Name0)) -> true
    ;   free_name(W, Name0)
    ),
    Name = Name0,
    (   world_object(W, Name, _, _, _) -> refuse('There is already an object called ~w.', [Name]) ; true ),
    pps(Args, PPs),
    (   arg_loc(Args, L) -> true
    ;   pp_with(PPs, [at, to, on], pp(_, loc(L))) -> true
    ;   refuse('Where shall I put ~w? Say, for example, "at 3 3 0".', [Name])
    ),
    insert_goals(NP, Name, L, Gs).
command(find, _, _, _, Args, W, D, goals([]), Focus) :- !,
    %   "find a block which is ...": choose the part, move nothing; "it"
    %   is then the part found, a guess when another is in the gripper
    (   first_object(Args, NP) -> part(W, D, NP, N) ; refuse('Find what?') ),
    world_held(W, H),
    (   H \== nothing, H \== N -> Focus = guess(N, [H]) ; Focus = N ).
command(stack, _, _, _, Args, W, D, Out, Focus) :-
    objects(Args, Os), pps(Args, []),
    stack_up_parts(W, D, Os, Ns), !,
    stack_up(W, Ns, Out, Focus).
command(stack, _, _, _, Args, W, D, goals([stack(A,B,C,L)]), A) :- !,
    objects(Args, Os), pps(Args, PPs),
    findall(NP, ( member(pp(on, nps(NPs)), PPs), member(NP, NPs) ), Ons),
    append(Os, Ons, All),
    (   All = [NA, NB, NC] -> true ; refuse('To stack I need three parts: stack A on B on C.') ),
    part(W, D, NA, A), part(W, D, NB, B), part(W, D, NC, C),
    (   pp_with(PPs, [at, to], PP) -> pp_point(W, D, PP, L)
    ;   arg_loc(Args, L) -> true
    ;   world_object(W, C, L, _, _)
    ).
command(T, _, _, _, Args, W, D, goals([G]), A) :-
    memberchk(T, [assemble, mate, fasten]), !,
    objects(Args, Os), pps(Args, PPs),
    (   Os = [_, _] -> All = Os
    ;   Os = [O1], pp_with(PPs, [with, to, on], pp(_, nps([O2|_]))) -> All = [O1, O2]
    ;   All = Os
    ),
    (   All = [NA, NB] -> true ; refuse('I need two parts for that.') ),
    part(W, D, NA, A), part(W, D, NB, B),
    (   T == assemble
    ->  (   pp_with(PPs, [at, in], PP) -> pp_point(W, D, PP, L)
        ;   arg_loc(Args, L) -> true
        ;   refuse('Where shall I assemble them? Say, for example, "at 8 0 0".')
        ),
        G = assemble(A, B, L)
    ;   G =.. [T, A, B]
    ).
command(T, _, Prts, _, Args, W, D, Out, Focus) :-
    memberchk(T, [put, move, fetch, set]), !,
    put_command(T, Prts, Args, W, D, Out, Focus).
command(_, V, _, _, _, _, _, _, _) :-
    ( V == '' -> refuse('I don''t know how to do that.') ; refuse('I don''t know how to ~w.', [V]) ).

memberchk_kind(NP, Ks) :- np_kind(NP, K), memberchk(K, Ks).

/*  "stack up two pyramids", "stack up both of the red blocks and either a
    green cube or a pyramid": groups of parts to choose from, one stack.
    Each noun phrase is a group: a count ("two pyramids") or "both"
    takes that many of its parts, "a green cube" one, "either A or B" one
    of A's and B's parts together.  Pragma chooses parts so that no
    pyramid is under another part (nothing stays on a point), the biggest
    at the bottom, and says which it chose; with no such choice the
    request is refused with the reason.  Only when some phrase counts or
    chooses (a count, both, plural, either): "stack A on B on C" is the
    planner's stack/4 as before.  */
stack_up_parts(W, D, Os, Gs) :-
    Os = [_|_],
    once(( member(NP, Os),
           ( np_prop(NP, count(_)) ; np_prop(NP, det(both)) ; np_prop(NP, det(either)) ; np_prop(NP, plural) ) )),
    stack_groups(W, D, Os, Gs).

stack_groups(_, _, [], []).
stack_groups(W, D, [NP1, NP2|NPs], [g(1, Ns, T)|Gs]) :-
    np_prop(NP1, det(either)), !,
    np_candidates(W, NP1, 0, Ns1), np_candidates(W, NP2, 0, Ns2),
    union(Ns1, Ns2, Ns),
    np_head_text(NP1, T1), np_text(NP2, T2), format(atom(T), "~w or ~w", [T1, T2]),
    stack_groups(W, D, NPs, Gs).
stack_groups(W, D, [NP|NPs], [g(K, Ns, T)|Gs]) :-
    np_candidates(W, NP, 0, Ns0),
    (   np_prop(NP, count(K0)) -> K = K0
    ;   np_prop(NP, det(both)) -> K = 2
    ;   np_prop(NP, plural) -> length(Ns0, K)
    ;   K = 1
    ),
    (   np_prop(NP, pron(them)) -> denote(W, D, NP, R), ( R = set(Ns) -> true ; Ns = [] ) ; Ns = Ns0 ),
    np_head_text(NP, T),
    (   np_prop(NP, det(both)), Ns \= [_, _]
    ->  denote_(W, NP, Ns, [], Ref), ref_one(Ref, _, Problem), stop(Problem)
    ;   true
    ),
    stack_groups(W, D, NPs, Gs).

%   The chosen parts, bottom first: the first choice (in the groups'
%   order of parts) whose parts are all different and that has at most
%   one pyramid, which goes on top.
stack_up(W, Gs, Out, Top) :-
    forall(member(g(K, Ns, T), Gs),
           ( length(Ns, L), L >= K -> true
           ; L =:= 0 -> refuse('I don''t see any ~w.', [T])
           ; number_text(K, KT), number_text(L, LT), refuse('I see only ~w ~w, not ~w.', [LT, T, KT]) )),
    aggregate_all(sum(K), member(g(K, _, _), Gs), Total),
    (   Total < 2 -> refuse('To stack I need at least two parts.') ; true ),
    (   choose_groups(Gs, [], Ns), exclude([N]>>attr_value(W, N, shape, pyramid), Ns, Flat),
        length(Ns, NT), length(Flat, NF), NF >= NT - 1
    ->  true
    ;   refuse('I can''t: nothing stays on a pyramid, and I would have to put a part on one.')
    ),
    subtract(Ns, Flat, Points),
    map_list_to_pairs([N, V]>>measure(W, size, N, V), Flat, Ps0),
    keysort(Ps0, Ps1), reverse(Ps1, Ps2), pairs_values(Ps2, Flat1),
    append(Flat1, Points, Bottom),
    reverse(Bottom, TopDown), TopDown = [Top|_],
    atomic_list_concat(TopDown, ' on ', ST),
    format(atom(Say), "I will stack ~w.", [ST]),
    stack_up_goals(W, Bottom, Goals),
    Out = seq([answer(Say), goals(Goals)]).

choose_groups([], Ns, Ns).
choose_groups([g(K, Cands, _)|Gs], Ns0, Ns) :-
    length(Pick, K), subseq_of(Cands, Pick), \+ ( member(P, Pick), memberchk(P, Ns0) ),
    append(Ns0, Pick, Ns1),
    choose_groups(Gs, Ns1, Ns).

subseq_of(_, []).
subseq_of([X|Xs], [X|Ys]) :- subseq_of(Xs, Ys).
subseq_of([_|Xs], Ys) :- Ys = [_|_], subseq_of(Xs, Ys).

%   Three parts: the planner's stack/4 where the bottom one stands (one
%   user task, so the memory says "stacking A on B on C"); two: putOn;
%   more: one putOn after another.
stack_up_goals(W, [C, B, A], [stack(A, B, C, L)]) :- !, world_object(W, C, L, _, _).
stack_up_goals(_, Bottom, Gs) :-
    findall(putOn(X, Y), nextto(Y, X, Bottom), Gs).

%   Nothing stays on a pyramid's point: a command that would put a part
%   on one is refused before anything moves.
pyramid_refusal(W, Out, T) :-
    sub_term(goals(Gs), Out), member(G, Gs),
    (   G = putOn(A, B) ; G = stack(A, B, _, _) ; G = stack(_, A, B, _) ),
    attr_value(W, B, shape, pyramid), !,
    format(atom(T), "I can't put ~w on ~w: nothing stays on a pyramid.", [A, B]).

%   "draw the world in cell.svg", "save a picture of the cell in cell.svg",
%   "show the world as a picture in cell.svg": the file name is an atom in
%   the goal, never code.  "save the moves in moves.mic" names MOVES.MIC.
picture_goal(T, Args, F, Out) :-
    (   \+ first_object(Args, _) -> K = world
    ;   first_object(Args, NP), np_kind(NP, K0), K = K0
    ),
    (   memberchk(K, [world, picture]) -> Out = goals([world(svg(F))])
    ;   K == moves, T == save -> Out = goals([saveMoves(F)])
    ;   refuse('I can only draw the whole cell: say, for example, "draw the world in cell.svg".')
    ).

parts(W, D, NPs, Ns) :-
    foldl(denoted_parts(W, D), NPs, [], Ns0),
    list_to_set(Ns0, Ns).

denoted_parts(W, D, NP, Ns0, Ns) :-
    denote(W, D, NP, Ref),
    ( Ref = set(S) -> true ; ref_one(Ref, N, P), ( P == none -> S = [N] ; stop(P) ) ),
    append(Ns0, S, Ns).

%   N is what a question asks for: it matches the subject and the
%   predicate noun phrase (either may be none) and the predicates hold.
answers_question(W, D, SNP, PNP, Preds, N) :-
    ( SNP == none -> true ; np_matches(W, SNP, N, 0) ),
    ( PNP == none -> true ; np_matches(W, PNP, N, 0) ),
    preds_hold(W, D, Preds, N).

%   The names NP stands for, after those found so far.
np_names_append(W, D, NP, Ns0, Ns) :-
    np_names(W, D, NP, Ms), append(Ns0, Ms, Ns).

integer_value(V, N) :- number(V), V =:= truncate(V), N is truncate(V).
tidy_number(V, N) :- ( integer_value(V, N0) -> N = N0 ; N = V ).

free_name(W, Name) :-
    between(1, inf, I), atom_concat(part, I, Name),
    \+ world_object(W, Name, _, _, _), !.

insert_goals(NP, Name, L, [insert(Name, L, Dim)|As]) :-
    ( np_prop(NP, shape(Sh)) -> true ; Sh = cube ),
    ( np_prop(NP, size(Sz)) -> true ; Sz = medium ),
    insert_dims(Sh, Sz, Dim),
    (   np_prop(NP, colour(C)) -> Cs = [set_attr(Name, colour, C)] ; Cs = [] ),
    append(Cs, [set_attr(Name, shape, Sh), set_attr(Name, size, Sz)], As).

%   A new part's dimensions from its shape and size: a cube of side 1, 1.5
%   or 2; a brick [2s, s, s].
insert_dims(Shape, Size, Dim) :-
    ( Size == small -> S = 1 ; Size == large -> S = 2 ; S = 1.5 ),
    (   Shape == block -> L is 2*S, Dim = [L, S, S] ; Dim = [S, S, S] ).

%   The point a PP names: a coordinate, or a part's position.
pp_point(_, _, pp(_, loc(L)), L) :- !.
pp_point(W, D, pp(_, nps([NP|_])), L) :- !,
    part(W, D, NP, N), world_object(W, N, L, _, _).
pp_point(_, _, _, _) :- refuse('Where?').

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   put / move / fetch: which phrase is the destination
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   In "put the block on part3 on part1" the first PP modifies the object
%   and the last is the destination; in "put part1 on the block on part3"
%   the last modifies the one before it.  Every split of the PPs into
%   modifiers of the object, a destination, and modifiers of the
%   destination is a reading; the first whose noun phrases all denote
%   (trying the destination from the last PP backwards) is taken.  A name
%   with a modifier is checked like any other phrase: "pick up part1 on
%   part3" says that part1 is not on part3.
from_or_of(pp(P, _)) :- memberchk(P, [from, of]).

put_command(T, Prts, Args, W, D, Out, Focus) :-
    objects(Args, Os), pps(Args, PPs0),
    exclude(from_or_of, PPs0, PPs),
    (   Os = [_, _|_]
    ->  multiple_objects(T, Os, PPs)
    ;   true
    ),
    findall(R, put_reading(T, Os, PPs, R), Rs),
    (   Rs == [] -> R0 = reading(Os, none) ; true ),
    (   Rs = [_|_], first_denoting(Rs, W, D, R1) -> R0 = R1
    ;   Rs = [R1|_] -> R0 = R1
    ;   true
    ),
    put_reading_outcome(T, Prts, Args, R0, W, D, Out, Focus).

multiple_objects(fetch, _, _) :- !,
    refuse('The gripper holds one part at a time: say which one to pick up first.').
multiple_objects(_, _, PPs) :-            % places for each: plural_put/6
    member(pp(P, nps([Dn|_])), PPs),
    (   place_relation(P) -> true ; memberchk(P, [on, to, at, in]), np_kind(Dn, table) ), !.
multiple_objects(_, [A, B|_], PPs) :-
    np_text(A, TA), np_text(B, TB),
    (   member(pp(P, nps([Dn|_])), PPs), memberchk(P, [on, to, onto, at, in]), np_is_part(Dn)
    ->  np_text(Dn, TD),
        refuse('Only one part fits on ~w. To stack them, say "put ~w on ~w and ~w on ~w".',
               [TD, TA, TD, TB, TA])
    ;   refuse('One place holds one part: say where ~w and ~w should each go.', [TA, TB])
    ).

%   reading(ObjectNPs, Dest): Dest is none or pp(Prep, Obj); modifiers
%   already attached to the noun phrases.
put_reading(T, Os, PPs, reading(Os1, Dest)) :-
    length(PPs, N),
    (   N =:= 0
    ->  Os1 = Os, Dest = none
    ;   N1 is N - 1, between(0, N1, K0), K is N1 - K0,     % K: destination index
        nth0(K, PPs, DestPP, _),
        destination_pp(T, DestPP),
        length(Before, K), append(Before, [DestPP|After], PPs),
        attach_chain(Os, Before, Os1),
        attach_dest(DestPP, After, Dest)
    ).
put_reading(fetch, Os, PPs, reading(Os1, none)) :-   % fetch: every PP a modifier
    PPs = [_|_],
    \+ ( member(pp(P, O), PPs), P \== on, O \= none ),
    attach_chain(Os, PPs, Os1).

destination_pp(fetch, pp(P, O)) :- !, P \== on, P \== under, O \== none.
destination_pp(_, pp(P, O)) :- P \== under, O \== none.

%   Each PP modifies the noun phrase before it: the object, then the
%   previous PP's object.
attach_chain(Os, [], Os) :- !.
attach_chain([O0|Os], [pp(P, Obj)|PPs], [O|Os]) :-
    chain_obj(Obj, PPs, Obj1),
    np_add_mod(O0, rel(P, Obj1), O).
attach_chain([], _, []).

chain_obj(nps([NP0|NPs]), PPs, nps([NP|NPs])) :- !, attach_chain([NP0], PPs, [NP]).
chain_obj(Obj, _, Obj).

attach_dest(pp(P, Obj), After, pp(P, Obj1)) :- chain_obj(Obj, After, Obj1).

first_denoting([R|Rs], W, D, Best) :-
    (   reading_denotes(R, W, D) -> Best = R ; first_denoting(Rs, W, D, Best) ).

reading_denotes(reading(Os, Dest), W, D) :-
    forall(member(NP, Os), ( np_is_part(NP) -> one_part(W, D, NP, _, none) ; true )),
    (   Dest = pp(_, nps([NP|_])), np_is_part(NP) -> one_part(W, D, NP, _, none) ; true ).

put_reading_outcome(T, _, _, reading(Os, Dest), W, D, Out, set(Ns)) :-
    Os = [_|_],
    foldl(np_names_append(W, D), Os, [], Ns),
    Ns = [_, _|_], !,
    plural_put(T, Ns, Dest, W, D, Out).
put_reading_outcome(T, Prts, Args, reading(Os, Dest), W, D, Out, A) :-
    world_held(W, Held),
    (   Os = [NP|_]
    ->  part(W, D, NP, A)
    ;   T == put, memberchk(down, Prts), Held == nothing
    ->  refuse('I am not holding anything.')
    ;   Held \== nothing, ( Dest \== none ; arg_loc(Args, _) )
    ->  A = Held
    ;   T == fetch -> refuse('What shall I pick up?')
    ;   refuse('What shall I move?')
    ),
    (   Dest == none, \+ arg_loc(Args, _)
    ->  (   memberchk(down, Prts)
        ->  (   Held == A
            ->  world_arm(W, [X,Y,_], _), Out = goals([placeAt([X,Y,0])])
            ;   refuse('I am not holding ~w.', [A])
            )
        ;   T == fetch -> Out = goals([fetch(A)])
        ;   refuse('Where shall I put ~w?', [A])
        )
    ;   Dest = pp(P, nps([DNP|_])), memberchk(P, [on, to, at, in, with]), np_kind(DNP, table)
    ->  table_spot(W, A, Held, Out)
    ;   Dest = pp(P, nps([DNP|DRest])), memberchk(P, [on, to, at, in, with])
    ->  (   DRest = [_|_] -> refuse('~w can go on one part only.', [A]) ; true ),
        part(W, D, DNP, B),
        (   A == B -> refuse('I cannot put ~w on itself.', [A]) ; true ),
        Out = goals([putOn(A, B)])
    ;   Dest = pp(P, nps([DNP|_])), place_relation(P)
    ->  (   np_kind(DNP, table) -> refuse('Say where on the table, or "on the table".') ; true ),
        part(W, D, DNP, B),
        (   A == B -> rel_word(P, RW0), refuse('I cannot put ~w ~w itself.', [A, RW0]) ; true ),
        relation_spot(W, P, A, B, Held, Out)
    ;   (   Dest = pp(_, _) -> pp_point(W, D, Dest, L) ; arg_loc(Args, L) ),
        (   Held == A -> Out = goals([placeAt(L)]) ; Out = goals([fetchFromTo(A, L)]) )
    ).

%   The parts a noun phrase of a command names: all of a plural or
%   quantified one ("all the red parts", "them"), else the one part.
np_names(W, D, NP, Ns) :-
    denote(W, D, NP, Ref),
    (   Ref = set(Ns0)
    ->  (   Ns0 == [] -> np_description(NP, T), refuse('I don''t see any ~w.', [T]) ; Ns = Ns0 )
    ;   part(W, D, NP, N), Ns = [N]
    ).

%!  plural_put(+Task, +Names, +Dest, +W, +D, -Out) is det.
%
%   "put all the cubes on the table", "put them next to part3": each part
%   gets its own free spot, chosen in turn against the world the ones
%   before it leave; the rehearsal then checks the whole request.  One
%   part on another, or several at one point, cannot be: refused.
plural_put(fetch, _, _, _, _, _) :- !,
    refuse('The gripper holds one part at a time: say which one to pick up first.').
plural_put(_, Ns, Dest, W, D, Out) :-
    names_text(Ns, ' and ', NT),
    (   Dest = pp(P, nps([DNP|_])), memberchk(P, [on, to, at, in, with]), np_kind(DNP, table)
    ->  exclude([N]>>part_support(W, N, on_table), Ns, Ns1),
        (   Ns1 == [] -> refuse('~w are already on the table.', [NT]) ; true ),
        spots_in_turn(W, on, table, Ns1, Ls),
        spots_text(Ls, ST), format(atom(T), "I will put ~w on the table.", [ST])
    ;   Dest = pp(P, nps([DNP|_])), place_relation(P)
    ->  part(W, D, DNP, B),
        exclude(==(B), Ns, Ns1),
        (   Ns1 == [] -> refuse('I cannot put ~w ~w itself.', [B, P]) ; true ),
        spots_in_turn(W, P, B, Ns1, Ls),
        rel_word(P, RW), spots_text(Ls, ST), format(atom(T), "I will put ~w, ~w ~w.", [ST, RW, B])
    ;   Dest = pp(P, nps([DNP|_])), memberchk(P, [on, to, onto, at, in])
    ->  part(W, D, DNP, B),
        refuse('Only one part fits on ~w: say which of ~w goes on it, and which on that one.', [B, NT])
    ;   Dest == none
    ->  refuse('Where shall I put ~w?', [NT])
    ;   refuse('One place holds one part: say where ~w should each go.', [NT])
    ),
    findall(fetchFromTo(N, L), member(N-L, Ls), Gs),
    Out = seq([answer(T), goals(Gs)]).

spots_in_turn(_, _, _, [], []).
spots_in_turn(W0, Rel, B, [N|Ns], [N-L|Ls]) :-
    (   place_spot(W0, Rel, N, B, spot_reachable, L)
    ->  world_update_object(W0, N, [obj(M,_,O,F,As), obj(M,L,O,F,As)]>>true, W1),
        ( world_held(W1, N) -> world_set_held(W1, nothing, W2) ; W2 = W1 ),
        spots_in_turn(W2, Rel, B, Ns, Ls)
    ;   B == (table)
    ->  refuse('I can find no free place on the table that I can reach for ~w.', [N])
    ;   rel_word(Rel, RW),
        refuse('I can find no free place ~w ~w that I can reach for ~w.', [RW, B, N])
    ).

spots_text(Ls, T) :-
    maplist([N-L, X]>>format(atom(X), "~w at ~w", [N, L]), Ls, Xs),
    names_text(Xs, ' and ', T).

%   "put part1 next to part3", "put it on the table": a free spot the
%   arm can reach (relations.pl's place_spot/6), said before it is done.
relation_spot(W, P, A, B, Held, Out) :-
    (   place_spot(W, P, A, B, spot_reachable, L)
    ->  rel_word(P, RW),
        format(atom(T), "I will put ~w at ~w, ~w ~w.", [A, L, RW, B]),
        move_to_spot(A, Held, L, T, Out)
    ;   rel_word(P, RW),
        refuse('I can find no free place ~w ~w that I can reach for ~w.', [RW, B, A])
    ).

table_spot(W, A, Held, Out) :-
    (   part_support(W, A, on_table) -> refuse('~w is already on the table.', [A]) ; true ),
    (   place_spot(W, on, A, table, spot_reachable, L)
    ->  format(atom(T), "I will put ~w on the table at ~w.", [A, L]),
        move_to_spot(A, Held, L, T, Out)
    ;   refuse('I can find no free place on the table that I can reach for ~w.', [A])
    ).

move_to_spot(A, Held, L, T, seq([answer(T), goals([G])])) :-
    (   Held == A -> G = placeAt(L) ; G = fetchFromTo(A, L) ).

spot_reachable(L) :- \+ planner:reach_problem(L, _).


/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Statements, claims and the user's words
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   A name as the user says it: the part, or the part an old name (from
%   before "call part3 superblock") now belongs to.
name_part(W, N0, N) :-
    (   world_object(W, N0, _, _, _) -> N = N0
    ;   alias_part(W, N0, 5, N1) -> N = N1
    ;   N = N0
    ).

%   An alias chain (superblock -> part3 -> bigblock) to a part of W.
alias_part(W, N0, Hops, N) :-
    Hops > 0, alias_(N0, N1), N1 \== N0,
    (   world_object(W, N1, _, _, _) -> N = N1
    ;   H1 is Hops - 1, alias_part(W, N1, H1, N)
    ), !.

%!  pragma_word(?Noun, ?Definition) is nondet.
%
%   The nouns the user defined: like(NP) ("a widget is a red cube") or
%   stack([Count-NP, ...]) ("a tower is a stack of three parts").
pragma_word(N, D) :- word_def_(N, D).

%   defined_noun(+Stem, -Noun, -Def): Stem is a defined noun or its plural.
defined_noun(S, N, D) :-
    (   word_def_(S, D) -> N = S
    ;   atom_concat(N, s, S), word_def_(N, D) -> true
    ;   atom_concat(N, es, S), word_def_(N, D)
    ).

%   statement(+Subj, +Items, +W, +D, -Out, -Focus)
%   "part1 is mine", "I own the parts which are not red", "a tower is a
%   stack of three parts", "a widget is a red cube", "part1 is red".
statement([NP], [np(Ws)], W, D, Out, Focus) :-
    np_words(Ws, ONP), np_prop(ONP, pron(mine)), !,
    np_names(W, D, NP, Ns),
    own_goals(Ns, Gs), Out = seq([goals(Gs), answer('I understand.')]), set_focus(Ns, Focus).
statement([NP], [ving(own)|Items], W, D, Out, Focus) :-
    np_prop(NP, pron(me)), !,
    (   phrase(nps(ONPs0), Items, Rest), attach_pps(ONPs0, Rest, ONPs) -> true
    ;   refuse('What do you own?')
    ),
    foldl(np_names_append(W, D), ONPs, [], Ns),
    own_goals(Ns, Gs), Out = seq([goals(Gs), answer('I understand.')]), set_focus(Ns, Focus).
statement([NP], [neg, ving(own)|Items], W, D, Out, Focus) :-      % "I don't own ..."
    np_prop(NP, pron(me)), !,
    (   phrase(nps(ONPs0), Items, Rest), attach_pps(ONPs0, Rest, ONPs) -> true
    ;   refuse('What do you not own?')
    ),
    foldl([O, A0, A]>>( denote(W, D, O, R),
                        ( R = set(Ms) -> true ; one_part(W, D, O, M, none) -> Ms = [M] ; Ms = [] ),
                        append(A0, Ms, A) ), ONPs, [], Ns),
    findall(set_attr(N, owner, none), member(N, Ns), Gs),
    Out = seq([goals(Gs), answer('I understand.')]), set_focus(Ns, Focus).
statement([SNP], [np(Ws)|Rest], _, _, Out, kind(S)) :-
    np_prop(SNP, new_word), np_prop(SNP, noun(S0)), !,
    (   np_prop(SNP, det(a)) -> true
    ;   refuse('To define a word, say what one is: "a tower is a stack of three parts".')
    ),
    ( atom_concat(S1, s, S0), np_prop(SNP, plural) -> S = S1 ; S = S0 ),
    np_words(Ws, DNP),
    (   np_prop(DNP, noun(K)), memberchk(K, [stack, pile])
    ->  (   (   Rest = [prep(of)|Rest1]
            ;   Rest = [rel, relv(contain)|Rest0], exclude(==(endrel), Rest0, Rest1)   % "a stack which contains ..."
            ),
            phrase(nps(PNPs), Rest1, [])
        ->  maplist(stack_unit, PNPs, Specs), Def = stack(Specs)
        ;   refuse('Say what the stack is made of: "a ~w is a stack of three parts".', [S])
        )
    ;   np_is_part(DNP), \+ np_prop(DNP, name(_)), Rest == []
    ->  Def = like(DNP)
    ;   refuse('I can learn a word for a kind of part ("a widget is a red cube") or for a stack of parts ("a tower is a stack of three parts").')
    ),
    def_text(Def, DT),
    format(atom(T), "I understand: a ~w is ~w.", [S, DT]),
    Out = seq([goals([define_word(S, Def)]), answer(T)]).
statement(Subj, Items, W, D, answer(T), Focus) :-
    phrase(preds(Preds), Items), Preds = [_|_], !,
    answer_question(is, none, Subj, Preds, false, W, D, answer(T0), Focus),
    ( T0 == 'Yes.' -> T = 'Yes, that is right.' ; T = T0 ).
statement([NP], [np(Ws)], W, D, answer(T), N) :-
    np_words(Ws, KNP), np_is_part(KNP), \+ np_prop(KNP, name(_)), !,
    part(W, D, NP, N),
    (   np_matches(W, KNP, N, 0) -> T = 'Yes, that is right.'
    ;   describe(W, N, DT), format(atom(T), "No. ~w", [DT])
    ).
statement(_, _, _, _, _, _) :-
    refuse('I don''t understand that statement.').

own_goals(Ns, Gs) :- findall(set_attr(N, owner, user), member(N, Ns), Gs).

%   "anything on part3" after "own": the PPs modify the object.
attach_pps(NPs, [], NPs) :- !.
attach_pps(NPs0, Items, NPs) :-
    append(Init, [Last0], NPs0),
    phrase(pps_items(PPs), Items),
    attach_chain([Last0], PPs, [Last]),
    append(Init, [Last], NPs).

pps_items([pp(P, O)|Ps]) --> [prep(P)], pp_object(O), !, pps_items(Ps).
pps_items([]) --> [].

%   "three parts" -> 3-NP; "a red cube" -> 1-NP
stack_unit(NP, K-NP) :-
    (   np_prop(NP, count(K0)) -> K = K0
    ;   np_prop(NP, plural) -> np_text(NP, T), refuse('How many ~w?', [T])
    ;   K = 1
    ).

def_text(like(NP), T) :- np_description(NP, D), format(atom(T), "a ~w", [D]).
def_text(stack(Specs), T) :-
    maplist([_-NP, X]>>np_head_text(NP, X), Specs, Xs),
    names_text(Xs, ' and ', XT), format(atom(T), "a stack of ~w", [XT]).

%   claim_answer(+NP, +Preds, +W, +D, -Text, -Focus)
%   "there are four parts on the table": No, only three of them: ...
claim_answer(NP, Preds, W, D, T, Focus) :-
    np_candidates(W, NP, 0, Ns0),
    include([N]>>preds_hold(W, D, Preds, N), Ns0, Ns),
    length(Ns, L), names_text(Ns, ' and ', NT), set_focus(Ns, Focus),
    (   np_prop(NP, count(K))
    ->  (   L =:= K -> format(atom(T), "Yes: ~w.", [NT])
        ;   L =:= 0 -> T = 'No, there are none.'
        ;   number_text(L, LT),
            (   L < K -> format(atom(T), "No, only ~w of them: ~w.", [LT, NT])
            ;   format(atom(T), "No, there are ~w of them: ~w.", [LT, NT])
            )
        )
    ;   L =:= 0 -> T = 'No, there is none.'
    ;   format(atom(T), "Yes: ~w.", [NT])
    ).

past_tense(T0, T) :-
    foldl([A-B, X0, X]>>( atomic_list_concat(Ps, A, X0), atomic_list_concat(Ps, B, X) ),
          ['there are'-'there were', 'there is'-'there was'], T0, T).

%   The piles of the world a stack definition fits: [Bottom, ..., Top],
%   a pile standing on the table, one part on each, as many parts as the
%   definition names, each part fitting a different one of its units.
stack_instances(W, stack(Specs), Piles) :-
    findall(P, ( world_objects(W, All), member(B, All), part_support(W, B, on_table),
                 pile_up(W, B, P), fits_specs(W, Specs, P) ), Piles).

pile_up(W, B, [B|Ps]) :-
    world_on_top_of(W, B, Tops),
    (   Tops == [] -> Ps = []
    ;   Tops = [T] -> pile_up(W, T, Ps)
    ).

fits_specs(W, Specs, Parts) :-
    foldl([K-NP, U0, U]>>( length(L, K), maplist(=(NP), L), append(U0, L, U) ), Specs, [], Units),
    length(Units, N), length(Parts, N),
    assign_units(W, Units, Parts).

assign_units(_, [], []).
assign_units(W, [U|Us], Parts) :-
    select(P, Parts, Rest), np_matches(W, U, P, 1), !,
    assign_units(W, Us, Rest).

pile_text(P, T) :- reverse(P, R), atomic_list_concat(R, ' on ', T).

%   "are there any towers?", "how many towers are there?"
kind_answer(Q, NP, W, T, kind(S)) :-
    np_prop(NP, noun(S0)), defined_noun(S0, S, Def), Def = stack(_),
    stack_instances(W, Def, Piles),
    maplist(pile_text, Piles, PTs), names_text(PTs, ' and ', PT),
    length(Piles, L),
    (   Q == how
    ->  (   L =:= 0 -> T = 'None.'
        ;   L =:= 1 -> format(atom(T), "One: ~w.", [PT])
        ;   number_text(L, LT0), upcase_first(LT0, LT), format(atom(T), "~w of them: ~w.", [LT, PT])
        )
    ;   (   L =:= 0 -> T = 'No.' ; format(atom(T), "Yes: ~w.", [PT]) )
    ).

%!  build_goals(+W, +Noun, +Def, -Out) is det.
%
%   "build one": the parts of a stack definition, chosen from the parts
%   that are free (on the table, nothing on them), the biggest footprint
%   at the bottom; refused when there are not enough.
build_goals(W, S, stack(Specs), Out) :- !,
    foldl([K-NP, U0, U]>>( length(L, K), maplist(=(NP), L), append(U0, L, U) ), Specs, [], Units),
    length(Units, N),
    (   N < 2 -> refuse('A stack of one part is just the part.') ; true ),
    world_objects(W, All),
    %   the free parts first (on the table, nothing on them); then any part
    %   not held: the planner clears what is on it and fetches it
    include([P]>>( part_support(W, P, on_table), world_on_top_of(W, P, []) ), All, Free),
    world_held(W, H),
    exclude([P]>>( memberchk(P, Free) ; P == H ), All, Others),
    append(Free, Others, Cands),
    (   length(Chosen, N), choose_units(W, Units, Cands, Chosen),
        exclude([P]>>attr_value(W, P, shape, pyramid), Chosen, Flat), length(Flat, NF), NF >= N - 1
    ->  true
    ;   number_text(N, NT),
        refuse('I need ~w parts of the right kind for a ~w, and I cannot find them.', [NT, S])
    ),
    %   the biggest footprint at the bottom, a pyramid on top (nothing
    %   stays on one)
    maplist([P, (Py-A)-P]>>( world_object_box(W, P, box(X0,X1,Y0,Y1,_,_)), A is -(X1-X0)*(Y1-Y0),
                             ( attr_value(W, P, shape, pyramid) -> Py = 1 ; Py = 0 ) ), Chosen, Ks),
    keysort(Ks, Sorted), pairs_values(Sorted, [Bottom|Up]),
    (   part_support(W, Bottom, on_table) -> stack_goals(W, Bottom, Up, Gs)   % its top cleared
    ;   place_spot(W, on, Bottom, table, spot_reachable, L)
    ->  stack_goals_at(Bottom, Up, L, Gs)
    ;   refuse('I can find no free place on the table for a ~w.', [S])
    ),
    pile_text([Bottom|Up], PT),
    format(atom(T), "I will build a ~w: ~w.", [S, PT]),
    Out = seq([answer(T), goals(Gs)]).
build_goals(_, S, _, _) :-
    refuse('A ~w is a kind of part; I can only build stacks of parts.', [S]).

choose_units(_, [], _, []).
choose_units(W, [U|Us], Free, [P|Ps]) :-
    select(P, Free, Rest), np_matches(W, U, P, 1),
    choose_units(W, Us, Rest, Ps).

%   A bottom part that is not free is brought to a free spot L first.
stack_goals_at(C, [B, A], L, [stack(A, B, C, L)]) :- !.
stack_goals_at(C, Up, L, [fetchFromTo(C, L)|Gs]) :-
    foldl([P, Prev-G0, P-G]>>append(G0, [putOn(P, Prev)], G), Up, C-[], _-Gs).

stack_goals(W, C, [B, A], [stack(A, B, C, L)]) :- !, world_object(W, C, L, _, _).
stack_goals(_, B, Up, Gs) :-
    foldl([P, Prev-G0, P-G]>>append(G0, [putOn(P, Prev)], G), Up, B-[], _-Gs).

%   The new words in a parse that are not words the user taught (a part's
%   name, a defined noun) and not being taught in this clause (the name in
%   "call ... superblock" or "... called bob", the noun a statement
%   defines): the first of them is said as an unknown word.
new_word_problem(Frames, Tokens, Msg) :-
    current_world(W),
    clauses(Frames, Cs), member(C, Cs),
    member(frame(Role, Ws), C), nth1(I, Ws, w(Tok, Stem, _, Prod, As)), memberchk(new-yes, As),
    \+ new_word_ok(W, C, Role, Ws, I, Tok, Stem, Prod), !,
    (   member(t(Tok, _, TAs), Tokens), memberchk(suggest-Sugg, TAs), Sugg = [_|_]
    ->  maplist([S, Q]>>format(atom(Q), "\"~w\"", [S]), Sugg, Qs),
        names_text(Qs, ' or ', ST),
        format(atom(Msg), "I don't know the word \"~w\". Did you mean ~w?", [Tok, ST])
    ;   format(atom(Msg), "I don't know the word \"~w\".", [Tok])
    ).

new_word_ok(W, _, _, _, _, Tok, _, 'NAME') :- name_part(W, Tok, N), world_object(W, N, _, _, _), !.
new_word_ok(_, _, _, Ws, I, _, _, 'NAME') :- I > 1, I0 is I - 1, nth1(I0, Ws, w(_,_,_,'CALLED',_)), !.
new_word_ok(_, C, _, _, _, _, _, 'NAME') :-
    member(frame(act, AWs), C), member(w(_, _, _, 'VERB', As), AWs), memberchk(task-name, As), !.
new_word_ok(_, _, _, _, _, _, Stem, 'NOUN') :- defined_noun(Stem, _, _), !.
new_word_ok(_, [frame(decl, _), frame(np, Ws)|_], np, Ws, _, _, _, 'NOUN').

%!  pragma_words_file(-File) is det.
%
%   Where "save the words" writes the user's nouns and names, and where
%   the shell reads them at start: $RVG_WORDS, else
%   $XDG_CONFIG_HOME/rvg/words.pl, else ~/.config/rvg/words.pl.
pragma_words_file(F) :-
    (   getenv('RVG_WORDS', F0), F0 \== '' -> F = F0
    ;   getenv('XDG_CONFIG_HOME', X), X \== '' -> atomic_list_concat([X, '/rvg/words.pl'], F)
    ;   getenv('HOME', H), H \== '' -> atomic_list_concat([H, '/.config/rvg/words.pl'], F)
    ;   F = 'rvg-words.pl'
    ).

%!  pragma_load_words is det.
%
%   Reads the words file once (if there is one): its terms are data,
%   word(Noun, Definition) and name(Old, New), each checked; nothing in it
%   is run.  A term that is not one of them is reported and skipped.
pragma_load_words :-
    (   words_loaded_ -> true
    ;   assertz(words_loaded_),
        pragma_words_file(F),
        (   exists_file(F)
        ->  catch(setup_call_cleanup(open(F, read, S), read_words(S, F), close(S)), E,
                  ( message_to_text(E, T), format(user_error, "rvg: ~w: ~w~n", [F, T]) ))
        ;   true
        )
    ).

read_words(S, F) :-
    repeat,
    read_term(S, T, [term_position(Pos)]),
    stream_position_data(line_count, Pos, Line),
    (   T == end_of_file -> !
    ;   load_word(T) -> fail
    ;   format(user_error, "rvg: ~w:~d: not a word or a name, skipped~n", [F, Line]), fail
    ).

load_word(word(N, D)) :- atom(N), valid_def(D), retractall(word_def_(N, _)), assertz(word_def_(N, D)).
%   name(Old, New): the part called Old was renamed New.  In a world that
%   still says Old, New names it; in one that says New, Old does.
load_word(name(Old, New)) :-
    atom(Old), atom(New),
    retractall(alias_(Old, _)), assertz(alias_(Old, New)),
    retractall(alias_(New, _)), assertz(alias_(New, Old)).

valid_def(like(np(Ps, Ms))) :- is_list(Ps), is_list(Ms), ground(Ps-Ms).
valid_def(stack(Specs)) :- is_list(Specs), Specs \== [],
    forall(member(S, Specs), ( S = K-np(Ps, Ms), integer(K), K > 0, is_list(Ps), is_list(Ms), ground(Ps-Ms) )).

%   "save the words": every defined noun and renamed part, written whole
%   (a temporary file, then rename) and only over a regular file (the
%   planner's checks for its pictures); Why when it cannot.
save_words(F, Why) :-
    pragma_words_file(F0),
    file_directory_name(F0, Dir),
    (   exists_directory(Dir) -> true ; catch(make_directory_path(Dir), _, true) ),
    planner:picture_target(F0, F, Problem),
    (   Problem == none
    ->  with_output_to(string(Text),
            ( format("% The words rvg learned (\"save the words\"); read as data, never run.~n"),
              forall(word_def_(N, D), format("~q.~n", [word(N, D)])),
              forall(alias_(O, N), format("~q.~n", [name(O, N)])) )),
        planner:replace_file_text(F, Text, Why)
    ;   Problem = file(Why) -> true
    ;   Why = 'the words file has no usable name'
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Questions
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%   Support: "what does the box contain?", "what does part5 support?" are
%   "what is on ...?"; "does part8 contain part5?" is "is part5 on part8?";
%   "what is the pyramid supported by?" and "is it supported?" say what
%   holds the part up (part_support/3: a part, the table, the gripper).
answer_question(Q, QNP, [S], Preds, E, W, D, Out, Focus) :-
    select(ving(V, Obj), Preds, Rest), memberchk(V, [support, contain]), !,
    (   Q == is, Obj = [O|_]
    ->  answer_question(is, QNP, [O], [pp(on, nps([S]))|Rest], E, W, D, Out, Focus)
    ;   Q == is
    ->  answer_question(is, QNP, none, [pp(on, nps([S]))|Rest], true, W, D, Out, Focus)
    ;   answer_question(Q, QNP, none, [pp(on, nps([S]))|Rest], E, W, D, Out, Focus)
    ).
answer_question(Q, QNP, none, Preds, E, W, D, Out, Focus) :-      % "which cube supports a pyramid?"
    QNP \== none, select(ving(V, Obj), Preds, Rest), memberchk(V, [support, contain]), Obj = [_|_], !,
    answer_question(Q, QNP, none, [pp(V, nps(Obj))|Rest], E, W, D, Out, Focus).
answer_question(Q, _, [S], Preds, _, W, D, answer(T), N) :-
    member(pred(As), Preds), member(supported-How, As), !,
    part(W, D, S, N), part_support(W, N, Sup),
    (   How == by, Q == what
    ->  (   Sup = on(B) -> format(atom(T), "~w.", [B])
        ;   Sup == on_table -> T = 'The table.'
        ;   Sup == in_gripper -> T = 'The gripper.'
        ;   T = 'Nothing.'
        )
    ;   Q == is
    ->  (   Sup = on(B) -> format(atom(T), "Yes, by ~w.", [B])
        ;   Sup == on_table -> T = 'Yes, by the table.'
        ;   Sup == in_gripper -> T = 'Yes, by the gripper.'
        ;   T = 'No.'
        )
    ;   refuse('What about it?')
    ).
answer_question(Q, QNP, Subj, _, Exist, W, _, answer(T), Focus) :-
    (   QNP \== none, memberchk(Q, [how, which]) -> NP = QNP
    ;   Q == is, Exist == true, Subj = [NP|_]
    ),
    kind_answer(Q, NP, W, T, Focus), !.
answer_question(Q, QNP, [Me|_], Preds, _, W, D, answer(T), Focus) :-
    np_prop(Me, pron(me)), select(ving(own, Obj), Preds, Rest), !,
    world_objects(W, All),
    (   Q == is
    ->  (   Obj = [ONP|_] -> include([X]>>(X = pp(_, _)), Rest, PPs), attach_chain([ONP], PPs, [ONP1])
        ;   refuse('Do you own what?')
        ),
        (   denote(W, D, ONP1, set(Ns))
        ->  include([N]>>attr_value(W, N, owner, user), Ns, Own),
            (   Own == [] -> T = 'No.', Focus = keep
            ;   names_text(Own, ' and ', OT), format(atom(T), "Yes: ~w.", [OT]), set_focus(Own, Focus)
            )
        ;   part(W, D, ONP1, N), Focus = N,
            ( attr_value(W, N, owner, user) -> T = 'Yes.' ; T = 'No.' )
        )
    ;   include([N]>>( attr_value(W, N, owner, user),
                       ( QNP == none -> true ; np_matches(W, QNP, N, 0) ) ), All, Own),
        (   Own == [] -> T = 'Nothing.', Focus = keep
        ;   names_text(Own, ' and ', OT), format(atom(T), "~w.", [OT]), set_focus(Own, Focus)
        )
    ).
answer_question(where, _, Subj, _, _, W, D, answer(T), Focus) :- !,
    (   Subj = [NP|_] -> true ; refuse('Where is what?') ),
    (   memberchk_kind(NP, [arm, gripper])
    ->  arm_text(W, AT), np_kind(NP, K), format(atom(T), "The ~w is at ~w.", [K, AT]), Focus = keep
    ;   part(W, D, NP, N), where_text(W, N, T), Focus = N
    ).
answer_question(_, QNP, Subj, _, _, W, D, answer(T), N) :-
    QNP \== none, memberchk_kind(QNP, [colour, shape, size]), !,
    (   Subj = [NP|_] -> part(W, D, NP, N) ; refuse('Of what?') ),
    np_kind(QNP, K),
    (   attr_value(W, N, K, V) -> format(atom(T), "~w is ~w.", [N, V])
    ;   format(atom(T), "I don't know the ~w of ~w.", [K, N])
    ).
answer_question(Q, _, Subj, Preds, _, W, D, answer(T), Focus) :-
    memberchk(ving(_, Obj), Preds), !,
    ( Subj = [S|_], \+ memberchk_kind(S, [arm, gripper, part]) -> true ; true ),
    world_held(W, H), Focus = keep,
    (   Q == is
    ->  (   ( Obj == none ; Obj = [O|_], np_prop(O, pron(any)) )
        ->  (   H \== nothing -> format(atom(T), "Yes, the gripper is holding ~w.", [H])
            ;   T = 'No, the gripper is holding nothing.'
            )
        ;   Obj = [O|_], part(W, D, O, N),
            (   H == N -> T = 'Yes.' ; format(atom(T), "No, the gripper is holding ~w.", [H]) )
        )
    ;   format(atom(T), "The gripper is holding ~w.", [H])
    ).
answer_question(Q, QNP, Subj, Preds, _, W, D, answer(T), Focus) :-
    (   memberchk(Q, [which, how])
    ;   Q == what, Subj == none
    ), !,
    (   member(pp(_, nps([G|_])), Preds), memberchk_kind(G, [gripper, arm])
    ->  world_held(W, H), format(atom(T), "The gripper is holding ~w.", [H]), Focus = keep
    ;   Q == what, \+ member(pp(_, _), Preds)
    ->  refuse('What about it?')
    ;   ( QNP == none -> Subj0 = Subj ; Subj0 = [QNP] ),
        ( Subj0 = [SNP|_] -> true ; SNP = none ),
        %   "which parts are cubes?": the phrase after the copula is a
        %   predicate too
        ( QNP \== none, Subj = [PNP|_] -> true ; PNP = none ),
        world_objects(W, All),
        include(answers_question(W, D, SNP, PNP, Preds), All, Ns),
        names_text(Ns, ' and ', NT),
        (   Q == how
        ->  count_text(Ns, T), set_focus(Ns, Focus)
        ;   Ns == [] -> T = 'Nothing.', Focus = keep
        ;   Q == what, Ns = [One], member(pp(P, O), Preds)
        ->  rel_word(P, RW), pp_target_text(O, TT),
            format(atom(T), "~w is ~w ~w.", [One, RW, TT]), Focus = One
        ;   format(atom(T), "~w.", [NT]),
            set_focus(Ns, Focus)
        )
    ).
answer_question(what, _, [NP|_], _, _, W, D, answer(T), Focus) :- !,
    (   memberchk_kind(NP, [arm, gripper])
    ->  np_kind(NP, K), arm_text(W, AT), world_held(W, H),
        format(atom(T), "The ~w is at ~w, holding ~w.", [K, AT, H]), Focus = keep
    ;   part(W, D, NP, N), describe(W, N, T), Focus = N
    ).
answer_question(is, _, Subj, Preds, true, W, D, answer(T), Focus) :- !,
    (   Subj = [NP|_] -> true ; refuse('Is there what?') ),
    world_objects(W, All),
    include([N]>>( np_matches(W, NP, N, 0), preds_hold(W, D, Preds, N) ), All, Ns),
    (   Ns == [] -> T = 'No.', Focus = keep
    ;   names_text(Ns, ' and ', NT), format(atom(T), "Yes: ~w.", [NT]),
        set_focus(Ns, Focus)
    ).
answer_question(is, _, Subj, Preds, _, W, D, answer(T), Focus) :- !,
    (   Subj = [NP|_] -> true ; refuse('Is what?') ),
    (   member(pred(As), Preds), memberchk(kind-there, As)
    ->  denote(W, D, NP, Ref), ( Ref = one(_) ; Ref = set([_|_]) -> T = 'Yes.' ; T = 'No.' ), Focus = keep
    ;   denote(W, D, NP, set(Ns))
    ->  quantified_answer(W, D, NP, Ns, Preds, T, Focus)
    ;   part(W, D, NP, N), Focus = N,
        (   preds_hold(W, D, Preds, N) -> T = 'Yes.'
        ;   member(not(P), Preds), \+ pred_holds(W, D, not(P), N)
        ->  ( P = pred(As), member(K-V, As), memberchk(K, [colour, size, shape])
            ->  format(atom(T), "No, ~w is ~w.", [N, V])
            ;   T = 'No.'
            )
        ;   member(pp(P, nps([TNP|_])), Preds), comparison(P, M, _),
            \+ pred_holds(W, D, pp(P, nps([TNP])), N)
        ->  part(W, D, TNP, B), measure(W, M, N, VN), measure(W, M, B, VB),
            compared_text(M, VN, VB, CT),
            format(atom(T), "No, ~w is ~w ~w.", [N, CT, B])
        ;   member(pp(P, nps([TNP|_])), Preds), place_relation(P),
            \+ pred_holds(W, D, pp(P, nps([TNP])), N)
        ->  where_text(W, N, WT), format(atom(T), "No, ~w", [WT])
        ;   member(pred(As), Preds), member(K-_, As), memberchk(K, [colour, size, shape])
        ->  ( attr_value(W, N, K, V) -> true ; V = 'something else' ),
            format(atom(T), "No, ~w is ~w.", [N, V])
        ;   part_support(W, N, S), support_text(S, ST),
            format(atom(T), "No, ~w is ~w.", [N, ST])
        )
    ).
answer_question(_, _, _, _, _, _, _, _, _) :-
    refuse('I don''t understand the question.').

preds_hold(W, D, Preds, N) :- forall(member(P, Preds), pred_holds(W, D, P, N)).

%   "are all the cubes on the table?", "is at least one of them red?",
%   "is no part on part3?": the noun phrase's quantifier over its set (a
%   plural without one means all of them).
quantified_answer(W, D, NP, Ns, Preds, T, Focus) :-
    ( quantified(NP, Q) -> true ; Q = all ),
    partition([N]>>preds_hold(W, D, Preds, N), Ns, Yes, No),
    (   Q == all
    ->  (   Ns == [] -> T = 'There are none.', Focus = keep
        ;   No == [] -> T = 'Yes.', set_focus(Ns, Focus)
        ;   names_text(No, ' and ', NT), ( No = [_] -> V = is ; V = are ),
            format(atom(T), "No: ~w ~w not.", [NT, V]), set_focus(No, Focus)
        )
    ;   Q == some
    ->  (   Yes == [] -> T = 'No.', Focus = keep
        ;   names_text(Yes, ' and ', YT), format(atom(T), "Yes: ~w.", [YT]), set_focus(Yes, Focus)
        )
    ;   (   Yes == [] -> T = 'Yes.', Focus = keep     % none
        ;   names_text(Yes, ' and ', YT), ( Yes = [_] -> V = is ; V = are ),
            format(atom(T), "No: ~w ~w.", [YT, V]), set_focus(Yes, Focus)
        )
    ).

%   What "it" and "them" refer to after an answer naming Ns.
set_focus([], keep) :- !.
set_focus([N], N) :- !.
set_focus(Ns, set(Ns)).

%   "Three of them: part1, part2 and part3."
count_text([], 'None.') :- !.
count_text([N], T) :- !, format(atom(T), "One: ~w.", [N]).
count_text(Ns, T) :-
    length(Ns, K), number_text(K, KT0), upcase_first(KT0, KT),
    names_text(Ns, ' and ', NT),
    format(atom(T), "~w of them: ~w.", [KT, NT]).

number_text(K, T) :-
    (   nth1(K, [one, two, three, four, five, six, seven, eight, nine, ten, eleven, twelve], T0)
    ->  T = T0
    ;   format(atom(T), "~d", [K])
    ).

pred_holds(W, D, not(P), N) :- !, \+ pred_holds(W, D, P, N).
pred_holds(W, _, pred(As), N) :- !,
    forall(( member(K-V, As), memberchk(K, [colour, size, shape]) ), attr_value(W, N, K, V)).
pred_holds(W, _, pp(_, loc(L)), N) :- !, at_point(W, N, L).
pred_holds(W, D, pp(P, nps([T|_])), N) :- !,
    (   np_kind(T, table) -> P == on, on_table(W, N)
    ;   memberchk_kind(T, [gripper, arm]) -> world_held(W, N)
    ;   np_prop(T, pron(supporter))
    ->  mod_holds(W, rel(P, nps([T])), N, 0)
    ;   np_prop(T, det(a)), np_is_part(T), \+ np_prop(T, cmp(_))
    ->  np_candidates(W, T, 0, Bs),       % "a pyramid": any of them
        member(B1, Bs), rel_holds(W, P, N, B1), !
    ;   quantified(T, all), np_is_part(T), \+ np_prop(T, pron(_)), relation_word(P)
    ->  np_candidates(W, T, 0, Bs0), exclude(==(N), Bs0, Bs),     % "bigger than every cube"
        Bs = [_|_], forall(member(B1, Bs), rel_holds(W, P, N, B1))
    ;   denote(W, D, T, Ref),
        (   Ref = one(B) -> Bs = [B]
        ;   Ref = set(Bs) -> true
        ;   Ref = special(_) -> Bs = []
        ;   ref_one(Ref, _, Problem), stop(Problem)
        ),
        member(B1, Bs), rel_holds(W, P, N, B1), !
    ).
pred_holds(_, _, ving(_, _), _) :- !.
pred_holds(_, _, _, _).

upcase_first(A, U) :-
    sub_atom(A, 0, 1, _, F), sub_atom(A, 1, _, 0, R),
    upcase_atom(F, FU), atom_concat(FU, R, U).

%   How A's measure VA compares with B's: "smaller than", "as tall as".
compared_text(M, VA, VB, T) :-
    (   abs(VA - VB) =< 1.0e-6 -> measure_words(M, _, _, T)
    ;   VA > VB -> measure_words(M, T, _, _)
    ;   measure_words(M, _, T, _)
    ).

measure_words(size, 'bigger than', 'smaller than', 'the same size as').
measure_words(height, 'taller than', 'shorter than', 'as tall as').
measure_words(width, 'wider than', 'narrower than', 'as wide as').
measure_words(length, 'longer than', 'shorter than', 'as long as').

rel_word(under, under) :- !.
rel_word(at, at) :- !.
rel_word(P, T) :- relation_text(P, T), !.
rel_word(_, on).

relation_text(left_of, 'to the left of').
relation_text(right_of, 'to the right of').
relation_text(behind, behind).
relation_text(in_front_of, 'in front of').
relation_text(next_to, 'next to').
relation_text(near, near).
relation_text(above, above).
relation_text(P, T) :-
    comparison(P, _, _), atomic_list_concat(Ws, '_', P), atomic_list_concat(Ws, ' ', T).

pp_target_text(loc(L), T) :- !, list_text(L, T).
pp_target_text(nps([NP|_]), T) :- !, np_text(NP, T).
pp_target_text(_, '').

names_text([], _, '').
names_text([N], _, N) :- !.
names_text(Ns, Last, T) :-
    append(Init, [L], Ns),
    atomic_list_concat(Init, ', ', I),
    atomic_list_concat([I, Last, L], T).

arm_text(W, T) :-
    (   world_arm(W, L, _) -> list_text(L, T) ; T = 'an unknown position' ).

where_text(W, N, T) :-
    world_object(W, N, L, _, _), list_text(L, LT),
    part_support(W, N, S), support_text(S, ST),
    format(atom(T), "~w is at ~w, ~w.", [N, LT, ST]).

%   "part1 is a small red cube at [5,5,0], on the table."
describe(W, N, T) :-
    world_object(W, N, L, _, _), list_text(L, LT),
    part_words(W, N, Words),
    article(Words, Art),
    part_support(W, N, S), support_text(S, ST),
    format(atom(T), "~w is ~w ~w at ~w, ~w.", [N, Art, Words, LT, ST]).

part_words(W, N, Words) :-
    findall(V, ( member(K, [size, colour]), attr_value(W, N, K, V) ), Vs),
    ( attr_value(W, N, shape, Sh) -> true ; Sh = part ),
    append(Vs, [Sh], Ws), atomic_list_concat(Ws, ' ', Words).

article(Words, A) :-
    sub_atom(Words, 0, 1, _, C), ( memberchk(C, [a,e,i,o,u]) -> A = an ; A = a ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The past: questions about what the arm did, and undo (memory.pl)

   A clause is about the past when its question is "why" or "when", when
   it has "did", "had", "was" or "were", or a time clause ("before you
   ..."), or when it is "undo ..." or "put ... back".  Its noun phrases
   are denoted now (part names do not change); the answer is computed
   when the line is performed, after the clauses before it have been
   done, so "pick up part2. why did you pick up part2?" on one line
   answers about the pick-up just made.  The event "that" and "it" mean
   (with "do"), and the elliptic "why?", is the event the last answer was
   about (event_focus_/1): after "why did you move part3?" -- "To clear
   the top of part2." it is the clearing, so "why did you do that?"
   walks up the goal tree.  After a request is performed it is that
   request.
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

:- dynamic event_focus_/1.

%   np_words/2 once: it leaves a choice point that loops on backtracking.
np_of(Ws, NP) :- once(np_words(Ws, NP)).

set_event_focus(N) :- retractall(event_focus_(_)), assertz(event_focus_(N)).

%   Questions Pragma cannot read yet and must not answer as if it could:
%   a particle with no verb ("is part1 up?").  ("on top of" in a question
%   is asked back about: on_top_of_reading/4.)
odd_question(Clause, 'I don''t understand the question.') :-
    memberchk(frame(q, _), Clause),
    member(frame(_, Ws), Clause), member(w(_,_,_,'QPRT',As), Ws),
    \+ ( memberchk(prt-P, As), memberchk(P, [now, then]) ),       % times, not particles
    \+ ( member(frame(act, AWs), Clause), member(w(_,_,_,'VING',_), AWs) ).

neg_or_start(I) :- ( I == neg ; I == prt(start) ), !.

%   past_clause(+Clause, +W, +D0, -D, -Outcome) is semidet.
past_clause(Clause, W, D0, D, Out) :-
    clause_items(Clause, Items0),
    exclude(neg_or_start, Items0, Items),
    past_items(Items),
    (   catch(past_form(Items, W, D0, Out0, Focus), stop(Out1), ( Out0 = Out1, Focus = keep ))
    ->  (   Out0 = ask(create(N)) -> format(atom(T), "There is no ~w in the world.", [N]), Out = error(T)
        ;   Out0 = ask(_) -> Out = error('Which part do you mean? Please name it.')
        ;   Out = Out0
        )
    ;   Out = error('I don''t understand that question about what I did.'), Focus = keep
    ),
    focus_discourse(Out, Focus, D0, D).

past_items(Items) :-
    (   memberchk(past, Items) -> true
    ;   member(sub(_), Items) -> true
    ;   Items = [q(Q)|_], memberchk(Q, [why, when]) -> true
    ;   memberchk(verb(undo, _), Items) -> true
    ;   memberchk(verb(T, _), Items), memberchk(T, [put, move, set]), memberchk(prt(back), Items)
    ).

%   The shapes of the clauses about the past.
past_form([verb(undo, _)|Rest], W, _, Out, keep) :- !,
    (   ( Rest == [] ; Rest = [np(Ws)], np_of(Ws, NP), np_prop(NP, pron(P)), memberchk(P, [that, it]) )
    ->  undo_outcome(last, W, Out)
    ;   refuse('I can undo the last request ("undo that"), or put a part back ("put part1 back").')
    ).
past_form(Items, W, D, Out, Focus) :-
    memberchk(prt(back), Items), memberchk(verb(_, _), Items), !,
    (   member(np(Ws), Items), np_of(Ws, NP), np_is_part(NP),
        \+ np_prop(NP, pron(them)), \+ np_prop(NP, plural)
    ->  part(W, D, NP, P), undo_outcome(part(P), W, Out), Focus = P
    ;   undo_outcome(last, W, Out), Focus = keep
    ).
past_form([q(why)], _, _, answer(recall(why(focus))), keep) :- !.
past_form([q(Q), past, np(You)|Rest], W, D, answer(recall(F)), Focus) :-
    you(You), !,
    phrase(past_event(W, D, E, Focus0), Rest, Rest1),
    past_question(Q, E, Rest1, W, D, F, Focus0, Focus).
past_form([q(how), past, qnp(QWs), np(You)|Rest], W, D, answer(recall(count_touched(E))), keep) :-
    you(You), np_of(QWs, _), !,
    phrase(([ving(touch)], [sub(while)], [np(You2)], { you(You2) }, past_event(W, D, E, _)), Rest, []).
past_form([q(what), past, np(You), ving(S)|_], _, _, _, _) :-     % "what did you do with part1?"
    you(You), do_stem(S), !,
    refuse('I can say what I did ("what did you do?"), not what I did with one part; ask "why did you move part1?".').
past_form([q(what), past, np(Ws), ving(support), sub(Sub), np(You)|Rest], W, D, answer(recall(past_on(P, Sub, E))), P) :-
    you(You), !,                          % "what did part3 support before you moved it?"
    np_of(Ws, NP), part(W, D, NP, P),
    phrase(past_event(W, d(P, []), E, _), Rest, []).
past_form([q(what), past, prep(on), np(Ws), sub(Sub), np(You)|Rest], W, D, answer(recall(past_on(P, Sub, E))), P) :-
    you(You), !,
    np_of(Ws, NP), part(W, D, NP, P),
    phrase(past_event(W, d(P, []), E, _), Rest, []).

you(Ws) :- member(w(_,_,_,'PRON',As), Ws), memberchk(pron-you, As), !.

%   past_question(+Q, +Event, +Rest, +W, +D, -Form, +Focus0, -Focus)
past_question(why, E, [], _, _, why(E), F, F) :- !.
past_question(when, E, [], _, _, when(E), F, F) :- !.
past_question(how, E, [], _, _, how(E), F, F) :- !.
past_question(what, do, [], _, _, what(last), _, keep) :- !.
past_question(what, focus, [], _, _, what(last), _, keep) :- !.
past_question(what, do, [sub(before), np(Ws)], _, _, what(before), _, keep) :-
    np_of(Ws, NP), np_prop(NP, pron(P)), memberchk(P, [that, it]), !.
past_question(did, E, [], _, _, did(E), F, F) :- !.
past_question(did, E, [sub(since), np(We), ving(S)], _, _, did(E), F, F) :-   % "since we began"
    memberchk(S, [begin, began, start, started]),
    np_of(We, NP), np_prop(NP, pron(we)), !.
past_question(had, E, [sub(Sub), np(You)|Rest], W, D, had(E, Sub, E2), F, F) :-
    you(You), phrase(past_event(W, D, E2, _), Rest, []), !.

%   past_event(+W, +D, -Event, -Focus): the verb and its arguments.
%   Event is ev(Verb, Parts, Dest) or focus ("do that", "do it", "do").
past_event(_, _, focus, keep) --> [ving(S)], { do_stem(S) }, [np(Ws)], { np_of(Ws, NP), np_prop(NP, pron(_)) }, !.
past_event(_, _, do, keep) --> [ving(S)], { do_stem(S) }, !.
past_event(W, D, ev(V, Ps, Dest), Focus) -->
    [ving(Stem)], prts(_),
    { event_verb(Stem, V) },
    ( { V == clear }, [prep(from)] -> [] ; [] ),      % "clear off part3"
    event_objects(W, D, Ps0),
    event_dest(W, D, Dest0),
    more_pps(W, D, Ons),
    {   V == stack, Dest0 = on(B)           % "stack A on B on C": every part
    ->  append([Ps0, [B], Ons], Ps), Dest = none
    ;   Ps = Ps0, Dest = Dest0
    },
    {   V = other(_)
    ->  refuse('I can tell about picking up, moving, putting, stacking, dropping, touching, clearing, assembling, mating, fastening and twisting parts.')
    ;   Ps == []
    ->  refuse('Which part? For example, "why did you move part1?"')
    ;   true
    },
    { Ps = [P|_], atom(P) -> Focus = P ; Focus = keep }.

do_stem(do).
do_stem(doing).
do_stem(done).

prts([P|Ps]) --> [prt(P)], !, prts(Ps).
prts([]) --> [].

event_objects(W, D, Ps) --> [np(Ws)], !, { np_of(Ws, NP), event_part(W, D, NP, Ps) }.
event_objects(_, _, []) --> [].

event_dest(W, D, on(B)) --> [prep(P)], { memberchk(P, [on, to]) }, [np(Ws)], !,
    { np_of(Ws, NP), past_part(W, D, NP, B) }.
event_dest(_, _, none) --> [].

%   "stack part1 on part2 on part3": the parts after the first only
%   narrow nothing (a stack is found by any part in it).
more_pps(W, D, [B|Bs]) --> [prep(on), np(Ws)], !,
    { np_of(Ws, NP), past_part(W, D, NP, B) }, more_pps(W, D, Bs).
more_pps(W, D, Bs) --> [prep(_), np(_)], !, more_pps(W, D, Bs).
more_pps(W, D, Bs) --> [prep(_), loc(_)], !, more_pps(W, D, Bs).
more_pps(_, _, []) --> [prep(from)], !.          % "clean it off"
more_pps(_, _, []) --> [prt(off)], !.
more_pps(_, _, []) --> [].

event_part(W, D, NP, [P]) :- past_part(W, D, NP, P).

%   A part named in a question about the past may be one that is no
%   longer in the world (fastened into another, removed): its name is
%   enough when a remembered world has it.
%   A description that fits several parts ("the green one") is
%   alt(Names, Text): the memory looks for an event with any of them.
past_part(W, D, NP, P) :-
    (   np_prop(NP, name(N)), \+ world_object(W, N, _, _, _), remembered_part(N)
    ->  P = N
    ;   \+ np_prop(NP, name(_)), \+ np_prop(NP, pron(_)),
        denote(W, D, NP, which(_, Ns))
    ->  np_text(NP, T), P = alt(Ns, T)
    ;   part(W, D, NP, P)
    ).

remembered_part(N) :-
    memory_requests(Rs), member(R, Rs), memory_world_before(R, WB), world_object(WB, N, _, _, _), !.

%   The verbs of events, by stem, to the kind of thing done.
event_verb(S, pickup) :- memberchk(S, [pick, fetch, get, grab, take, lift, grasp, grip, hold]), !.
event_verb(S, move) :- memberchk(S, [move, carry, bring]), !.
event_verb(S, put) :- memberchk(S, [put, place, set]), !.
event_verb(stack, stack) :- !.
event_verb(S, drop) :- memberchk(S, [drop, release]), !.
event_verb(touch, touch) :- !.
event_verb(S, clear) :- memberchk(S, [clear, clean]), !.
event_verb(assemble, assemble) :- !.
event_verb(S, mate) :- memberchk(S, [mate, screw]), !.
event_verb(S, fasten) :- memberchk(S, [fasten, glue, weld]), !.
event_verb(S, twist) :- memberchk(S, [twist, turn, rotate]), !.
event_verb(S, other(S)).

/* The answers, at perform time. */

%!  recall_text(+Form, -Text) is det.
recall_text(Form, Text) :-
    (   catch(recall(Form, Text0), stop(T), Text0 = T) -> Text = Text0
    ;   Text = 'I don''t remember that.'
    ).

recall(what(last), T) :- !,
    (   memory_requests(Rs), last(Rs, R)
    ->  set_event_focus(R), request_past(R, P), format(atom(T), "I ~w.", [P])
    ;   T = 'I have not done anything yet.'
    ).
recall(what(before), T) :- !,
    focus_node(N), memory_request_of(N, R), memory_requests(Rs),
    (   nextto(R0, R, Rs)
    ->  set_event_focus(R0), request_past(R0, P), format(atom(T), "Before that, I ~w.", [P])
    ;   T = 'Nothing before that.'
    ).
recall(why(E), T) :- !,
    event_node(E, N),
    (   purpose(N, P)
    ->  set_event_focus(P), purpose_text(P, T)
    ;   T = 'Because you asked me to.'
    ).
recall(when(E), T) :- !,
    event_node(E, N), set_event_focus(N),
    memory_request_of(N, R),
    (   task_ancestor(N, A)
    ->  phrase_of(A, gerund, G), format(atom(T), "While I was ~w.", [G])
    ;   memory_requests(Rs), nextto(R, R1, Rs)
    ->  request_past(R1, P), format(atom(T), "Before I ~w.", [P])
    ;   memory_requests(Rs), nextto(R0, R, Rs)
    ->  request_past(R0, P), format(atom(T), "After I ~w.", [P])
    ;   T = 'When you asked me to.'
    ).
recall(how(E), T) :- !,
    event_node(E, N0), set_event_focus(N0),
    single_task(N0, N),
    steps(N, Ss),
    (   Ss == [], memory_world_before(N, WB), memory_world_after(N, WA), WB == WA
    ->  T = 'I did not have to do anything: it was already done.'
    ;   Ss == []
    ->  phrase_of(N, gerund, G), format(atom(T), "By ~w.", [G])
    ;   maplist([S, G]>>phrase_of(S, gerund, G), Ss, Gs),
        atomic_list_concat(Gs, '; then ', GT),
        format(atom(T), "By ~w.", [GT])
    ).
recall(did(E), T) :- !,
    (   catch(event_node(E, N), stop(_), fail)
    ->  set_event_focus(N), T = 'Yes.'
    ;   E = ev(V, Ps, Dest), never_text(V, Ps, Dest, NT), format(atom(T), "No, ~w", [NT])
    ).
recall(had(E, Sub, E2), T) :- !,
    event_node(E2, N2), memory_span(N2, S2, End2),
    (   Sub == after -> Lim = End2 ; Lim = S2 ),
    (   event_nodes(E, Ns), member(N, Ns), memory_span(N, S, _),
        ( Sub == after -> S > Lim ; S < Lim )
    ->  set_event_focus(N), T = 'Yes.'
    ;   T = 'No.'
    ).
recall(count_touched(E), T) :- !,
    event_node(E, N), memory_touched(N, Ps),
    count_text(Ps, T).
recall(past_on(P, Sub, E), T) :- !,
    event_node(E, N), set_event_focus(N),           % "then" is now that time
    (   Sub == after -> memory_world_after(N, W) ; memory_world_before(N, W) ),
    findall(O, ( world_object(W, O, _, _, _), rel_holds(W, on, O, P) ), Os),
    (   Os == [] -> T = 'Nothing.' ; names_text(Os, ' and ', OT), format(atom(T), "~w.", [OT]) ).


focus_node(N) :-
    (   event_focus_(N0), memory_node(N0, _) -> N = N0
    ;   memory_requests(Rs), last(Rs, N0) -> N = N0
    ;   stop('I have not done anything yet.')
    ).

%   event_node(+Event, -Node): the node an event phrase means -- the most
%   recent of the outermost nodes that match -- or stop with the failed
%   presupposition said plainly.
event_node(focus, N) :- !, focus_node(N).
event_node(do, N) :- !, focus_node(N).
event_node(E, N) :-
    event_nodes(E, Ns),
    (   last(Ns, N0) -> N = N0
    ;   E = ev(V, Ps, Dest), never_text(V, Ps, Dest, T), stop(T)
    ).

%   Every outermost matching node, in time order.
%   A part renamed since ("call part5 superblock") is found in the memory
%   by any of its names: the events name it as it was called then.
event_nodes(ev(V, Ps, Dest), Ns) :-
    memory_nodes(All),
    include([N]>>( once(( maplist(name_then, Ps, Ps1), dest_then(Dest, Dest1),
                          node_matches(V, Ps1, Dest1, N),
                          \+ ( memory_ancestor(N, A), node_matches(V, Ps1, Dest1, A) ) )) ), All, Ns).

name_then(alt(Ns, _), Q) :- !, member(P, Ns), name_then(P, Q).
name_then(P, Q) :- ( Q = P ; alias_(Q, P), Q \== P ).     % alias_(Old, Now)

dest_then(on(B), on(Q)) :- !, name_then(B, Q).
dest_then(D, D).

node_matches(V, Ps, Dest, N) :-
    memory_node(N, K0),
    ( K0 = task(K) -> true ; K = K0 ),
    kind_matches(V, K, Ps, Dest, N).

kind_matches(pickup, fetch(P), [P], none, _).
kind_matches(move, K, [P], Dest, N) :-
    memberchk(K, [fetchFromTo(P, _), putOn(P, _), placeAt(_)]),
    moved_part(N, K, P),
    ( Dest == none -> true ; Dest = on(B), memory_world_after(N, W), world_rests_on(W, P, B) ).
kind_matches(move, store(P, _), [P], none, _).
kind_matches(move, restore(P, _), [P], none, _).
kind_matches(put, K, Ps, Dest, N) :- kind_matches(move, K, Ps, Dest, N).
kind_matches(stack, stack(A, B, C, _), Ps, _, _) :-
    (   Ps = [_, _, _] -> Ps == [A, B, C]
    ;   forall(member(P, Ps), memberchk(P, [A, B, C]))
    ).
kind_matches(drop, unGrip, [P], _, N) :-
    memory_parent(N, R), memory_node(R, request(_, _, _)),
    memory_world_before(N, W), world_held(W, P).
kind_matches(touch, fetch(P), [P], _, _).
kind_matches(touch, motion(moved(_, _, P)), [P], _, _).
kind_matches(touch, motion(rotated(_, P, _, _)), [P], _, _).
kind_matches(clear, clear_top(P), [P], _, _).
kind_matches(assemble, assemble(A, B, _), Ps, _, _) :- forall(member(P, Ps), memberchk(P, [A, B])).
kind_matches(mate, mate(A, B), Ps, _, _) :- forall(member(P, Ps), memberchk(P, [A, B])).
kind_matches(fasten, fasten(A, B), Ps, _, _) :- forall(member(P, Ps), memberchk(P, [A, B])).
kind_matches(twist, twist(P), [P], _, _).

moved_part(_, fetchFromTo(P, _), P).
moved_part(_, putOn(P, _), P).
moved_part(N, placeAt(_), P) :- memory_world_before(N, W), world_held(W, P).

%   "I never dropped part2."
never_text(V, Ps0, Dest0, T) :-
    maplist([P0, P1]>>( P0 = alt(_, X) -> P1 = X ; P1 = P0 ), Ps0, Ps),
    ( Dest0 = on(alt(_, X)) -> Dest = on(X) ; Dest = Dest0 ),
    verb_past(V, VP),
    (   Ps = [P|Ons]
    ->  maplist([X, Y]>>format(atom(Y), " on ~w", [X]), Ons, OTs),
        atomic_list_concat([' ', P|OTs], O)
    ;   O = ''
    ),
    (   Dest = on(B) -> format(atom(DT), " on ~w", [B]) ; DT = '' ),
    (   V == pickup -> format(atom(T), "I never picked~w up~w.", [O, DT])
    ;   format(atom(T), "I never ~w~w~w.", [VP, O, DT])
    ).

verb_past(pickup, picked).
verb_past(move, moved).
verb_past(put, put).
verb_past(stack, stacked).
verb_past(drop, dropped).
verb_past(touch, touched).
verb_past(clear, cleared).
verb_past(assemble, assembled).
verb_past(mate, mated).
verb_past(fasten, fastened).
verb_past(twist, twisted).

%   purpose(+Node, -Purpose): the goal Node was done for, skipping the
%   nodes that are the same act said again (the fetchFromTo that does a
%   putOn, the fetch that begins a restore, approach and depart inside a
%   place); fails when the answer is "Because you asked me to."
purpose(N, P) :-
    memory_parent(N, P0),
    memory_node(P0, K),
    (   K = request(_, _, _) -> fail
    ;   same_act(N, P0) -> purpose(P0, P)
    ;   means(P0) -> purpose(P0, P)
    ;   P = P0
    ).

%   Steps that are only how the arm gets somewhere are not purposes: a
%   spot cleared while approaching is cleared for what the approach is
%   for.
means(N) :-
    memory_node(N, K),
    (   K = approach(_) -> true
    ;   K == depart -> true
    ;   K = placeAt(_), memory_parent(N, G), memory_node(G, GK), GK = fetchFromTo(_, _)
    ).

same_act(N, P) :-
    memory_node(N, KN), memory_node(P, KP0), ( KP0 = task(KP) -> true ; KP = KP0 ),
    (   KN =@= KP                                   % a task and its own subtask
    ;   KN = fetchFromTo(A, on(B)), KP = putOn(A, B)
    ;   KN = fetchFromTo(A, _), KP = fetchFromTo(A, _)
    ;   KN = putOn(A, B), KP = putOn(A, B)
    ;   KN = motion(_)
    ), !.

purpose_text(P, T) :-
    phrase_of(P, infinitive, I),
    capitalise(I, I1),
    format(atom(T), "To ~w.", [I1]).

capitalise(T, T).

task_ancestor(N, A) :-
    memory_ancestor(N, A), memory_node(A, task(_)), !.

single_task(N0, N) :-
    (   memory_node(N0, request(_, _, _)), memory_children(N0, [T]) -> N = T ; N = N0 ).

%   The steps of a node, for "how": its children, a child that is the
%   same act said again replaced by its own steps.
steps(N, Ss) :-
    memory_children(N, Cs0), exclude(attribute_task, Cs0, Cs),
    foldl([C, S0, S]>>( same_act(C, N), \+ memory_node(C, motion(_)) -> steps(C, CS), append(S0, CS, S)
                      ; append(S0, [C], S) ), Cs, [], Ss).

%   "insert a red cube" also sets the new part's colour, shape and size:
%   those tasks are part of the insert, not things to tell.
attribute_task(N) :- memory_node(N, task(G)), functor(G, F, _), memberchk(F, [set_attr, clear_attr]).

request_past(R, P) :-
    memory_children(R, Ts0), exclude(attribute_task, Ts0, Ts),
    maplist([T, X]>>phrase_of(T, past, X), Ts, Xs),
    names_text(Xs, ' and then ', P).

%   phrase_of(+Node, +Form, -Text): what a node did, as an infinitive
%   ("put part1 on part2"), a gerund ("putting part1 on part2") or in the
%   past ("put part1 on part2"), from the node's kind and its worlds.
phrase_of(N, Form, T) :-
    memory_node(N, K0),
    (   K0 = task(K) -> true ; K = K0 ),
    (   act_words(K, N, V, Rest) -> true ; goal_line(K, Rest), V = do ),
    verb_form(V, Form, VF),
    (   Rest == '' -> T = VF ; format(atom(T), "~w ~w", [VF, Rest]) ).

act_words(stack(A, B, C, L), _, stack, R) :- list_text(L, LT), format(atom(R), "~w on ~w on ~w at ~w", [A, B, C, LT]).
act_words(assemble(A, B, L), _, assemble, R) :- list_text(L, LT), format(atom(R), "~w and ~w at ~w", [A, B, LT]).
act_words(putOn(A, B), _, put, R) :- format(atom(R), "~w on ~w", [A, B]).
act_words(fetchFromTo(A, top_spot(_, _)), N, move, R) :- !, where_after(N, A, R).
act_words(fetchFromTo(A, on(B)), _, put, R) :- !, format(atom(R), "~w on ~w", [A, B]).
act_words(fetchFromTo(A, _), N, move, R) :- where_after(N, A, R).
act_words(fetch(A), _, pick, R) :- format(atom(R), "up ~w", [A]).
act_words(placeAt(L), N, put, R) :-
    memory_world_before(N, W), world_held(W, H),
    (   H == nothing -> list_text(L, LT), format(atom(R), "the arm down at ~w", [LT])
    ;   memory_world_after(N, WA), world_rests_on(WA, H, B) -> format(atom(R), "~w down on ~w", [H, B])
    ;   memory_world_after(N, WA), world_object(WA, H, LA, _, _) -> list_text(LA, LT), format(atom(R), "~w down at ~w", [H, LT])
    ;   list_text(L, LT), format(atom(R), "~w down at ~w", [H, LT])
    ).
act_words(clear_top(O), _, clear, R) :- format(atom(R), "the top of ~w", [O]).
act_words(store(H, For), _, put, R) :- format(atom(R), "~w out of the way to pick up ~w", [H, For]).
act_words(clear_spot(L, H), _, clear, R) :- list_text(L, LT), format(atom(R), "~w for ~w", [LT, H]).
act_words(restore(H, L), _, take, R) :- list_text(L, LT), format(atom(R), "~w back to ~w", [H, LT]).
act_words(approach(L), _, move, R) :- list_text(L, LT), format(atom(R), "the arm to ~w", [LT]).
act_words(depart, _, raise, 'the arm').
act_words(rotate(D), _, turn, R) :- num_text(D, DT), format(atom(R), "the gripper ~w degrees", [DT]).
act_words(mate(A, B), _, mate, R) :- format(atom(R), "~w with ~w", [A, B]).
act_words(twist(A), _, twist, A).
act_words(fasten(A, B), _, fasten, R) :- format(atom(R), "~w to ~w", [A, B]).
act_words(moveArm(L), _, move, R) :- list_text(L, LT), format(atom(R), "the arm to ~w", [LT]).
act_words(unGrip, N, drop, H) :- memory_world_before(N, W), world_held(W, H), H \== nothing, !.
act_words(unGrip, _, open, 'the gripper').
act_words(rotateGripper(D), _, turn, R) :- num_text(D, DT), format(atom(R), "the gripper ~w degrees", [DT]).
act_words(grip, _, close, 'the gripper').
act_words(remove(A), _, remove, A).
act_words(insert(A, L, _), _, insert, R) :- list_text(L, LT), format(atom(R), "~w at ~w", [A, LT]).
act_words(speed(S), _, set, R) :- format(atom(R), "the speed to ~w", [S]).
act_words(motion(moved(_, p(X,Y,Z,_,_,_), _)), _, move, R) :- list_text([X,Y,Z], LT), format(atom(R), "the arm to ~w", [LT]).
act_words(motion(opened(_, _)), _, open, 'the gripper').
act_words(motion(gripped(_, _, _)), _, close, 'the gripper').
act_words(motion(rotated(D, _, _, _)), _, turn, R) :- num_text(D, DT), format(atom(R), "the gripper ~w degrees", [DT]).

where_after(N, A, R) :-
    memory_world_after(N, W),
    (   world_rests_on(W, A, B) -> format(atom(R), "~w onto ~w", [A, B])
    ;   world_object(W, A, L, _, _) -> list_text(L, LT), format(atom(R), "~w to ~w", [A, LT])
    ;   R = A
    ).

verb_form(V, infinitive, V).
verb_form(V, gerund, G) :- verb_forms(V, G, _).
verb_form(V, past, P) :- verb_forms(V, _, P).

verb_forms(stack, stacking, stacked).
verb_forms(assemble, assembling, assembled).
verb_forms(put, putting, put).
verb_forms(move, moving, moved).
verb_forms(pick, picking, picked).
verb_forms(clear, clearing, cleared).
verb_forms(take, taking, took).
verb_forms(raise, raising, raised).
verb_forms(turn, turning, turned).
verb_forms(mate, mating, mated).
verb_forms(twist, twisting, twisted).
verb_forms(fasten, fastening, fastened).
verb_forms(open, opening, opened).
verb_forms(close, closing, closed).
verb_forms(remove, removing, removed).
verb_forms(insert, inserting, inserted).
verb_forms(set, setting, set).
verb_forms(do, doing, did).
verb_forms(drop, dropping, dropped).

/* Undo: the motions that bring the parts back where a request found them. */

%   undo_outcome(+What, +W, -Outcome): What is last (every part the last
%   request moved) or part(P) (P, to where the last request that moved
%   it found it).  The goals are rehearsed like any request's.
undo_outcome(_, _, _) :-
    nb_current(pragma_goals_before, true), !,
    refuse('"undo that" and "put it back" go on a line of their own (I plan them from what was done before the line)').
undo_outcome(What, W, Out) :-
    memory_requests(Rs),
    (   Rs == [] -> refuse('I have not done anything to undo.') ; true ),
    (   What == last
    ->  last(Rs, R), memory_world_before(R, WT0),
        memory_world_after(R, WA0),
        (   same_parts(W, WA0) -> true
        ;   refuse('The parts are no longer where my last request left them (was the world reset?), so I will not undo it.')
        ),
        findall(P, ( world_object(W, P, L, _, _), world_object(WT0, P, L0, _, _),
                     ( \+ same_point(L, L0) ; world_held(W, P), \+ world_held(WT0, P) ) ), Ps0),
        findall(P, ( world_object(WT0, P, _, _, _), \+ world_object(W, P, _, _, _) ), Gone)
    ;   What = part(P1),
        (   reverse(Rs, Rev), member(R, Rev), memory_world_before(R, WB), memory_world_after(R, WA),
            world_object(WB, P1, L1, _, _), world_object(WA, P1, L2, _, _), \+ same_point(L1, L2)
        ->  memory_world_before(R, WT0), Ps0 = [P1], Gone = [],
            (   world_object(W, P1, L3, _, _), same_point(L2, L3) -> true
            ;   refuse('~w is no longer where I left it (was the world reset?), so I will not put it back.', [P1])
            )
        ;   refuse('I never moved ~w.', [P1])
        )
    ),
    (   Gone = [G|_] -> refuse('I cannot bring back ~w: it is no longer in the world.', [G]) ; true ),
    (   Ps0 == [] -> refuse('Everything is already where it was; there is nothing to put back.') ; true ),
    (   undo_order(Ps0, W, WT0, Order) -> true
    ;   Ps0 = [P], world_object(WT0, P, L, _, _), list_text(L, LT),
        world_rests_on(WT0, P, B), world_object(WT0, B, LB0, _, _),
        \+ ( world_object(W, B, LB, _, _), same_point(LB, LB0) )
    ->  refuse('I cannot put ~w back at ~w: it was on ~w, which is not there now.', [P, LT, B])
    ;   Ps0 = [P], world_object(WT0, P, L, _, _), list_text(L, LT)
    ->  refuse('I cannot put ~w back at ~w: something is in the way.', [P, LT])
    ;   refuse('I cannot see an order in which to put them back one by one.')
    ),
    maplist([P-L, fetchFromTo(P, L)]>>true, Order, Gs),
    maplist([P-L, X]>>( list_text(L, LT), format(atom(X), "~w back at ~w", [P, LT]) ), Order, Xs),
    names_text(Xs, ' and ', XT),
    format(atom(T), "I put ~w.", [XT]),
    Out = seq([goals(Gs), answer(T)]).

%   Every part of W is where it is in W1, and no other.
same_parts(W, W1) :-
    world_objects(W, Ns), world_objects(W1, Ns1), msort(Ns, S), msort(Ns1, S),
    forall(( world_object(W, N, L, _, _), world_object(W1, N, L1, _, _) ), same_point(L, L1)).

%   An order in which each part can go straight to its old place: nothing
%   on it, its old support already back, its old spot free.
undo_order([], _, _, []) :- !.
undo_order(Ps, W, WT, [P-L|Order]) :-
    select(P, Ps, Rest),
    world_object(WT, P, L, _, _),
    world_on_top_of(W, P, Tops), exclude(==(P), Tops, []),
    (   world_rests_on(WT, P, B) -> \+ memberchk(B, Rest) ; true ),
    ( world_held(W, P) -> world_set_held(W, nothing, W0) ; W0 = W ),
    world_update_object(W0, P, [obj(N,_,O,F,A), obj(N,L,O,F,A)]>>true, W1),
    \+ world_problem(W1, _),
    !,
    undo_order(Rest, W1, WT, Order).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Goals of Pragma's own (not planner tasks)
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

pragma_goal(english_help(_)).
pragma_goal(show_world).
pragma_goal(reset_world).
pragma_goal(define_word(_, _)).
pragma_goal(save_words).

run_pragma_goal(english_help(prolog)) :- !, planner:help.
run_pragma_goal(english_help(_)) :- !, forall(english_help_line(L), format("~w~n", [L])).
run_pragma_goal(show_world) :- !, current_world(W), show_world(W).
run_pragma_goal(define_word(S, Def)) :- !,
    retractall(word_def_(S, _)), assertz(word_def_(S, Def)).
run_pragma_goal(note_alias(Old, New)) :- !,
    retractall(alias_(Old, _)), assertz(alias_(Old, New)),
    forall(retract(alias_(A, Old)), assertz(alias_(A, New))).
run_pragma_goal(save_words) :- !,
    retractall(pragma_failed_(_)),
    save_words(F, Why),
    (   Why == none
    ->  aggregate_all(count, word_def_(_, _), NW), aggregate_all(count, alias_(_, _), NN),
        format("I saved ~d word(s) and ~d name(s) in ~w; the shell reads them when it starts.~n", [NW, NN, F])
    ;   format(atom(R), "~w: ~w", [F, Why]), assertz(pragma_failed_(R)), fail
    ).
run_pragma_goal(reset_world) :- !,
    reset_world(W), set_world(W), retractall(planner:motionCommand(_,_,_)),
    (   planner:setting_value(connected, yes)
    ->  format("The parts are back as they were at the start; the arm stays where it is.~n")
    ;   format("The world is back as it was at the start.~n")
    ).

english_help_line('Say what the arm should do, or ask about the parts.  For example:').
english_help_line('  put the red cube on the blue block      pick up part2 and put it at 2 5 0').
english_help_line('  stack part1 on part2 on part3 at 3 3 0  assemble part1 and part2 at 8 0 0').
english_help_line('  move the arm to 5 5 5    rotate the gripper 90 degrees    open the gripper').
english_help_line('  insert a small red cube called part4 at 3 3 0         remove part4').
english_help_line('  where is part1?   what is on part3?   which cubes are on the table?').
english_help_line('  how many parts are red?   is part2 on part1?   what is the gripper holding?').
english_help_line('  what did you do?   why did you move part2?   how did you do it?   undo that').
english_help_line('  show the world    reset the world    save the moves    trace the moves').
english_help_line('  draw the world in cell.svg        (a picture of the cell: top and side view)').
english_help_line('  connect the robot    set the speed to 5    quit').
english_help_line('Several commands may go in one line ("and", ", then", or separate sentences);').
english_help_line('the whole line is checked first, and nothing moves unless all of it can be done.').
english_help_line('Coordinates are inches: "at 3 3 0", "(3, 3, 0)" or "[3,3,0]".').
english_help_line('"help prolog" shows the planner''s predicates (Table 3-1); "?- Goal" runs one').
english_help_line('when rvg was started with --prolog.').

show_world(W) :-
    world_objects(W, Ns),
    forall(member(N, Ns),
           (   world_object(W, N, L, [_,R,_], [X,Y,Z]),
               list_text(L, LT), part_words(W, N, Words),
               maplist(num_text, [X,Y,Z], [XT,YT,ZT]),
               part_support(W, N, S), support_text(S, ST),
               num_text(R, RT),
               (   R =:= 0 -> Rot = '' ; format(atom(Rot), ", turned ~w degrees", [RT]) ),
               format("~w: a ~w, ~w x ~w x ~w in, at ~w, ~w~w.~n",
                      [N, Words, XT, YT, ZT, LT, ST, Rot])
           )),
    (   Ns == [] -> format("There are no parts.~n") ; true ),
    arm_text(W, AT), world_held(W, H),
    format("The arm is at ~w; the gripper is holding ~w.~n", [AT, H]).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   Goals as text (--goals) and in English (messages)
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  goal_line(+Goal, -Text) is det.  putOn(part1,part2), fetchFromTo(part1,[2,5,0]).
goal_line(G, T) :-
    (   G = english_help(english) -> T = help
    ;   G = english_help(prolog) -> T = 'help(prolog)'
    ;   atom(G) -> T = G
    ;   G =.. [F|As], maplist(arg_text, As, Ts),
        atomic_list_concat(Ts, ',', A), format(atom(T), "~w(~w)", [F, A])
    ).

arg_text(A, T) :- is_list(A), !, list_text(A, T).
arg_text(A, T) :- number(A), !, num_text(A, T).
arg_text(A, T) :- format(atom(T), "~q", [A]).

goal_english(fetch(A), T) :- !, format(atom(T), "pick up ~w", [A]).
goal_english(putOn(A, B), T) :- !, format(atom(T), "put ~w on ~w", [A, B]).
goal_english(fetchFromTo(A, L), T) :- !, list_text(L, LT), format(atom(T), "move ~w to ~w", [A, LT]).
goal_english(placeAt(L), T) :- !, list_text(L, LT), format(atom(T), "put it down at ~w", [LT]).
goal_english(stack(A, B, C, L), T) :- !, list_text(L, LT),
    format(atom(T), "stack ~w on ~w on ~w at ~w", [A, B, C, LT]).
goal_english(assemble(A, B, L), T) :- !, list_text(L, LT),
    format(atom(T), "assemble ~w and ~w at ~w", [A, B, LT]).
goal_english(mate(A, B), T) :- !, format(atom(T), "mate ~w with ~w", [A, B]).
goal_english(fasten(A, B), T) :- !, format(atom(T), "fasten ~w to ~w", [A, B]).
goal_english(remove(A), T) :- !, format(atom(T), "remove ~w", [A]).
goal_english(insert(A, L, _), T) :- !, list_text(L, LT), format(atom(T), "insert ~w at ~w", [A, LT]).
goal_english(approach(L), T) :- !, list_text(L, LT), format(atom(T), "approach ~w", [LT]).
goal_english(moveArm(L), T) :- !, list_text(L, LT), format(atom(T), "move the arm to ~w", [LT]).
goal_english(rotateGripper(D), T) :- !, num_text(D, DT), format(atom(T), "rotate the gripper ~w degrees", [DT]).
goal_english(grip, 'close the gripper') :- !.
goal_english(unGrip, 'open the gripper') :- !.
goal_english(depart, 'raise the arm') :- !.
goal_english(world(svg(F)), T) :- !, format(atom(T), "draw the world in ~w", [F]).
goal_english(save_words, 'save the words') :- !.
goal_english(rename(A, B), T) :- !, format(atom(T), "call ~w ~w", [A, B]).
goal_english(define_word(S, _), T) :- !, format(atom(T), "learn the word ~w", [S]).
goal_english(saveMoves(F), T) :- atom(F), \+ memberchk(F, [yes, no]), !, format(atom(T), "save the moves in ~w", [F]).
goal_english(G, T) :- goal_line(G, T).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   The driver: one input line
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  pragma_line(+Input, -Status) is det.
%
%   Status is ok, failed or quit.  Prints the answers, the planner's
%   report (unless quiet) and every message.
pragma_line(Input, Status) :-
    (   option(trace, true)
    ->  format("  term: ~W~n", [Input, [quoted(true), max_depth(0)]])
    ;   true
    ),
    catch(line_(Input, Status0), E,
          ( message_to_text(E, T), format("Internal error: ~w~n", [T]), Status0 = failed )),
    Status = Status0,
    flush_output.

line_(input(_, Tokens, unknown(I, Sugg)), failed) :- !,
    nth0(I, Tokens, t(Tok, _, _)),
    (   Sugg = [_|_]
    ->  maplist([S, Q]>>format(atom(Q), "\"~w\"", [S]), Sugg, Qs),
        names_text(Qs, ' or ', ST),
        format("I don't know the word \"~w\". Did you mean ~w?~n", [Tok, ST])
    ;   format("I don't know the word \"~w\".~n", [Tok])
    ).
line_(input(_, Tokens, fail(_, budget(N))), failed) :- !,
    length(Tokens, NT),
    format("That sentence is too long or too ambiguous for me: ~d words took more than ~D parse steps, my limit. Please say it in shorter sentences.~n", [NT, N]).
line_(input(Text, Tokens, fail(I, _Trace)), failed) :- !,
    length(Tokens, N),
    (   I < N, nth0(I, Tokens, t(Tok, _, _)), \+ memberchk(Tok, ['.', '?'])
    ->  (   I > 0, I1 is I - 1, nth0(I1, Tokens, t(Prev, _, _))
        ->  format("I don't understand \"~w\": I did not expect \"~w\" after \"~w\".~n",
                   [Text, Tok, Prev])
        ;   format("I don't understand \"~w\": I did not expect \"~w\" at the start.~n",
                   [Text, Tok])
        )
    ;   format("I don't understand \"~w\": it stops before it is complete.~n", [Text])
    ).
line_(input(_, Tokens, parse(Frames)), failed) :-
    pragma_load_words,
    new_word_problem(Frames, Tokens, Msg), !,
    format("~w~n", [Msg]).
line_(input(Text, _, parse(Frames)), Status) :-
    nb_setval(pragma_line_text, Text),
    clauses(Frames, Cs),
    discourse(D0),
    request(Cs, D0, Status).

%   plan(Steps, D): every clause interpreted, in rehearsal; Steps are
%   step(Goals) and say(Text) in order.
request(Cs, D0, Status) :-
    current_world(W0),
    planner:setting_value(auto_answer, Mode),
    catch(rehearse_clauses(Cs, W0, D0, 1, Steps, D, Questions, Mode),
          refused(Msg), true),
    set_world(W0),
    (   nonvar(Msg)
    ->  ( Msg == '' -> true ; format("~w~n", [Msg]) ), Status = failed
    ;   ask_consent(Questions, Mode, Answers)
    ->  once_said(Steps, [], Steps1),
        perform_steps(Steps1, Answers, Status0),
        ( Status0 == ok -> set_discourse(D) ; true ),
        Status = Status0
    ;   Status = failed
    ).


%   "I own ..., but I don't own ...": the same answer twice in one
%   request ("I understand.") is said once.
once_said([], _, []).
once_said([say(T)|Ss], Said, Out) :- atom(T), !,
    (   memberchk(T, Said) -> Out = Out1 ; Out = [say(T)|Out1] ),
    once_said(Ss, [T|Said], Out1).
once_said([S|Ss], Said, [S|Out]) :- once_said(Ss, Said, Out).

%   The clauses one after another, each against the world the steps
%   before it leave (rehearsed).  Questions collects the planner's own
%   yes/no questions the rehearsal met (answered yes there).
rehearse_clauses([], _, D, _, [], D, [], _).
rehearse_clauses([C|Cs], W, D0, K, Steps, D, Qs, Mode) :-
    ( K =:= 1 -> nb_setval(pragma_goals_before, false) ; true ),
    interpret_asking(C, W, D0, D1, Out),
    ( Out \= answer(_), Out \= quit -> nb_setval(pragma_goals_before, true) ; true ),
    outcome_steps(Out, K, Mode, Steps00, Qs0, Quit),
    clause_text(C, CT),
    maplist(tag_step(CT), Steps00, Steps0),
    append(Steps0, Steps1, Steps),
    (   Quit == true
    ->  Steps1 = [], D = D1, Qs = Qs0
    ;   current_world(W1),
        K1 is K + 1,
        rehearse_clauses(Cs, W1, D1, K1, Steps1, D, Qs1, Mode),
        append(Qs0, Qs1, Qs)
    ).

%   A step of planner goals carries the words of the clause it came from,
%   for the event memory (request_started/3, memory.pl).
tag_step(CT, step(Gs), step(Gs, CT)) :- !.
tag_step(_, S, S).

clause_text(C, T) :-
    findall(Tok, ( member(frame(R, Ws), C), R \== end, member(w(Tok, _, _, _, _), Ws) ), Toks),
    atomic_list_concat(Toks, ' ', T).

outcome_steps(quit, _, _, [quit], [], true).
outcome_steps(error(T), K, _, _, _, _) :-
    refusal(K, none, T, Msg), throw(refused(Msg)).
outcome_steps(answer(T), _, _, [say(T)], [], false).
outcome_steps(goals(Gs), K, Mode, [step(Gs)], Qs, false) :-
    rehearse_goals(Gs, K, Mode, Qs).
outcome_steps(seq(Outs), K, Mode, Steps, Qs, Quit) :-
    foldl([O, S0-Q0-_, S-Q-U]>>( outcome_steps(O, K, Mode, S1, Q1, U),
                               append(S0, S1, S), append(Q0, Q1, Q) ),
          Outs, []-[]-false, Steps-Qs-Quit).

%   A clause's outcome, after the user has answered its questions back.
%   Creating a part the clause named is a step of its own, before the
%   clause's: Out is then seq([goals(Inserts), Out1]).
interpret_asking(C, W, D0, D, Out) :-
    interpret(C, W, D0, D1, Out0),
    (   Out0 = ask(Q)
    ->  question_back(Q, W, Resolution),
        resolved(Resolution, C, W, D0, D, Out)
    ;   D = D1, Out = Out0
    ).

resolved(chose(N), C, W, d(It, Ch), D, Out) :-
    interpret_asking(C, W, d(It, [N|Ch]), D, Out).
resolved(create(Gs, _), C, W, D0, D, Out) :-
    setup_call_cleanup(
        set_world(W),
        ( rehearse_goals(Gs, 1, yes, _),
          current_world(W1),
          interpret_asking(C, W1, D0, D, Out1) ),
        set_world(W)),
    Out = seq([goals(Gs), Out1]).
resolved(stop(T), _, _, D, D, error(T)).

%!  question_back(+Q, +W, -Resolution)
%
%   Asks the user and reads the answer: chose(Name), create(Goals, Name)
%   or stop(Text).
question_back(which(T, Ns), W, Res) :-
    names_text(Ns, ' or ', NT),
    length(Ns, Count), numlist(1, Count, Is),
    format("Which ~w do you mean: ~w?~n", [T, NT]),
    (   option(answers, true)
    ->  findall(L, ( nth1(I, Ns, N), member(I, Is), format(atom(L), "~d. ~w", [I, N]) ), Ls),
        atomic_list_concat(Ls, '   ', Menu),
        format("  ~w   (a name, a number, a description, or \"never mind\")~n", [Menu]),
        which_answer(Ns, W, 3, Res)
    ;   Res = stop('')
    ).
question_back(reading(P, Ph), _, Res) :-
    format("I'm not sure what you mean by \"on top of\" in the phrase \"~w\". Do you mean:~n", [Ph]),
    (   option(answers, true)
    ->  format("  1. directly on the surface   2. anywhere on top of   (a number, or \"never mind\")~n"),
        reading_answer(P, 3, Res)
    ;   Res = stop('')
    ).
question_back(create(N), _, Res) :-
    format("There is no ~w in the world. Shall I create it?~n", [N]),
    (   option(answers, true)
    ->  format("  Say where (for example \"at 3 3 0\"), or \"no\".~n"),
        create_answer(N, 3, Res)
    ;   Res = stop('')
    ).

which_answer(Ns, W, Tries, Res) :-
    read_answer_line("which? ", Line),
    (   Line == end_of_file
    ->  Res = stop('No answer was given, so I did nothing.')
    ;   answer_words(Line, Ws),
        (   never_mind(Ws) -> Res = stop('All right, I did nothing.')
        ;   Ws = [X], atom_number(X, I), integer(I), nth1(I, Ns, N) -> Res = chose(N)
        ;   member(N, Ns), memberchk(N, Ws) -> Res = chose(N)
        ;   description_choice(Ws, Ns, W, N) -> Res = chose(N)
        ;   Tries > 1
        ->  names_text(Ns, ' or ', NT),
            format("Please say ~w, a number from the list, or \"never mind\".~n", [NT]),
            T1 is Tries - 1, which_answer(Ns, W, T1, Res)
        ;   Res = stop('That is not one of them, so I did nothing.')
        )
    ).

reading_answer(P, Tries, Res) :-
    read_answer_line("which? ", Line),
    (   Line == end_of_file
    ->  Res = stop('No answer was given, so I did nothing.')
    ;   answer_words(Line, Ws),
        (   never_mind(Ws) -> Res = stop('All right, I did nothing.')
        ;   ( Ws = ['1'] ; memberchk(directly, Ws) ) -> Res = chose(reading(P, on))
        ;   ( Ws = ['2'] ; memberchk(anywhere, Ws) ) -> Res = chose(reading(P, above))
        ;   Tries > 1
        ->  format("Please say 1 or 2, or \"never mind\".~n"),
            T1 is Tries - 1, reading_answer(P, T1, Res)
        ;   Res = stop('That is not one of them, so I did nothing.')
        )
    ).

%   "the green one", "green", "the big one": the one choice with those
%   attributes.
description_choice(Ws, Ns, W, N) :-
    findall(K-V, ( member(Wd, Ws), word_value(Wd, K, V) ), KVs),
    KVs = [_|_],
    include([N0]>>forall(member(K-V, KVs), attr_value(W, N0, K, V)), Ns, [N]).

word_value(Wd, K, V) :-
    member(K-Syn, [ colour-[red-red, green-green, blue-blue, yellow-yellow, white-white, black-black],
                    size-[small-small, little-small, tiny-small, medium-medium, big-large, large-large],
                    shape-[cube-cube, block-block, brick-block] ]),
    memberchk(Wd-V, Syn).

create_answer(N, Tries, Res) :-
    read_answer_line("create? ", Line),
    (   Line == end_of_file
    ->  Res = stop('No answer was given, so I did nothing.')
    ;   answer_words(Line, Ws0),
        ( Ws0 = [at|Ws] -> true ; Ws = Ws0 ),
        (   Ws = [n] ; Ws = [no] ; never_mind(Ws)
        )
    ->  Res = stop('All right, I did nothing.')
    ;   answer_point(Line, L)
    ->  insert_goals(np([], []), N, L, Gs), Res = create(Gs, N)
    ;   answer_words(Line, Ws1), ( Ws1 = [y] ; Ws1 = [yes] ), Tries > 1
    ->  format("Where shall I put ~w? Say, for example, \"at 3 3 0\".~n", [N]),
        T1 is Tries - 1, create_answer(N, T1, Res)
    ;   Tries > 1
    ->  format("Please say where, for example \"at 3 3 0\", or \"no\".~n"),
        T1 is Tries - 1, create_answer(N, T1, Res)
    ;   Res = stop('I did not understand where, so I did nothing.')
    ).

answer_words(Line, Ws) :-
    string_lower(Line, L),
    split_string(L, " \t,.?!()[]", " \t,.?!()[]", Parts),
    exclude(==(""), Parts, Parts1),
    maplist([S, A]>>atom_string(A, S), Parts1, Ws).

never_mind(Ws) :- ( Ws = [never, mind] ; Ws = [nevermind] ; Ws = [cancel] ; Ws = [none] ), !.

%   "3 3 0", "at 3 3 0", "[3,3,0]", "(3, 3, 0)"
answer_point(Line, [X,Y,Z]) :-
    answer_words(Line, Ws0),
    ( Ws0 = [at|Ws] -> true ; Ws = Ws0 ),
    maplist([A, N]>>atom_number(A, N), Ws, [X,Y,Z]).

%   Runs Goals in rehearsal; a failure refuses the whole request.
rehearse_goals(Gs, K, Mode, Questions) :-
    (   Mode == ask -> RMode = record ; RMode = Mode ),
    motion_rehearse(ask_rehearsal(RMode, rehearse_each(Gs, K), Questions)).

rehearse_each(Gs, K) :-
    forall(nth1(I, Gs, G),
           (   rehearse_goal(G)
           ->  true
           ;   ( planner:last_failure(R) -> true ; R = 'it could not be done' ),
               length(Gs, N),
               ( N > 1 -> Which = step(I, G) ; Which = whole(G) ),
               refusal(K, Which, R, Msg),
               throw(refused(Msg))
           )).

%   Only the world changes in rehearsal: settings, files and the robot
%   link are left alone (their goals cannot fail on the world).
rehearse_goal(G) :- pragma_goal(G), !, ( G == reset_world -> with_output_to(string(_), reset_world(W)), set_world(W) ; true ).
rehearse_goal(world(svg(F))) :- !,
    (   planner:picture_refusal(F, Why) -> refusal_reason(Why), fail ; true ).
rehearse_goal(saveMoves(F)) :- atom(F), \+ memberchk(F, [yes, no]), !,
    (   miclog:miclog_problem(F, Why) -> refusal_reason(Why), fail ; true ).
rehearse_goal(G) :- no_rehearsal(G), !.
rehearse_goal(G) :- with_output_to(string(_), planner:G).

%   Writing a file is not a world change, but a file that cannot be
%   written refuses the request before anything moves; Why is what the
%   refusal says.
refusal_reason(Why) :-
    retractall(planner:last_failure_(_)), assertz(planner:last_failure_(Why)).

no_rehearsal(G) :- functor(G, F, _),
    memberchk(F, [saveMoves, traceMoves, connected, robotPort, speed, help, world,
                  autoAnswer, safePlacement]).

%   "I cannot move part1 to [1,1,0]: ... Nothing was done."
%   "Part 3 of your request (put it down at [5,5,0]) cannot be done: ..."
refusal(K, Which, Reason, Msg) :-
    reason_text(Reason, RT),
    (   Which = step(I, G) -> goal_english(G, E), format(atom(Part), " (~w, step ~d)", [E, I])
    ;   Which = whole(G) -> goal_english(G, E), format(atom(Part), " (~w)", [E])
    ;   Part = ''
    ),
    (   Which == none, ( K =:= 1 ; Reason == '' )
    ->  Msg = Reason
    ;   K > 1
    ->  format(atom(Msg), "Part ~d of your request~w cannot be done: ~w. Nothing was done.", [K, Part, RT])
    ;   Which = whole(G1)
    ->  goal_english(G1, E1), format(atom(Msg), "I cannot ~w: ~w. Nothing was done.", [E1, RT])
    ;   format(atom(Msg), "I cannot do that~w: ~w. Nothing was done.", [Part, RT])
    ).

reason_text(R, T) :-
    format(atom(T0), "~w", [R]),
    (   sub_atom(T0, B, 1, 0, '.') -> sub_atom(T0, 0, B, _, T) ; T = T0 ).

%   The planner's own questions met in rehearsal, asked before anything
%   moves; the answers are replayed when the steps are performed.
ask_consent([], _, []) :- !.
ask_consent(Qs, ask, Answers) :- !,
    maplist(consent, Qs, Answers),
    (   memberchk(no, Answers)
    ->  format("Then I cannot do it. Nothing was done.~n"), fail
    ;   true
    ).
ask_consent(Qs, Mode, Answers) :- maplist(=(Mode), Qs, Answers).

consent(Q, A) :-
    normalize_space(atom(P), Q),
    consent_(P, 3, A).

consent_(P, Tries, A) :-
    format(atom(Prompt), "~w ", [P]),
    read_answer_line(Prompt, Line),
    (   Line == end_of_file -> A = no
    ;   answer_words(Line, Ws),
        (   ( Ws = [y] ; Ws = [yes] ) -> A = yes
        ;   ( Ws = [n] ; Ws = [no] ; never_mind(Ws) ) -> A = no
        ;   Tries > 1 -> format("Please answer y or n.~n"), T1 is Tries - 1, consent_(P, T1, A)
        ;   A = no
        )
    ).

%   The steps for real.  A step that fails now (the arm, not the plan:
%   a fault on the line) stops the request and says what was done.
perform_steps(Steps, Answers, Status) :-
    ask_with_answers(Answers, perform_steps_(Steps, 0, Status)).

perform_steps_([], _, ok).
perform_steps_([quit|_], _, quit) :- !, format("Goodbye.~n").
perform_steps_([say(T0)|Ss], Done, St) :- !,
    ( T0 = recall(F) -> recall_text(F, T) ; T = T0 ),     % about the past: now
    ( option(goals, true) -> format("answer: ~w~n", [T]) ; format("~w~n", [T]) ),
    perform_steps_(Ss, Done, St).
perform_steps_([step(Gs, CT)|Ss], Done, St) :- !,
    (   include(counts_as_request, Gs, [_|_])
    ->  ( nb_current(pragma_line_text, Line) -> true ; Line = CT ),
        motion_notify(request_started(Line, CT, Gs)),
        (   perform_goals(Gs, Done, Done1) -> Ok = ok ; Ok = failed ),
        motion_notify(request_ended(Ok)),
        retractall(event_focus_(_))               % "that" is now this request
    ;   (   perform_goals(Gs, Done, Done1) -> Ok = ok ; Ok = failed )
    ),
    step_done(Ok, Ss, Done1, St).
perform_steps_([step(Gs)|Ss], Done, St) :-
    (   perform_goals(Gs, Done, Done1) -> Ok = ok ; Ok = failed ),
    step_done(Ok, Ss, Done1, St).

step_done(failed, _, _, failed).
step_done(ok, Ss, Done1, St) :-
    (   Ss == [], Done1 > 0, option(goals, false), option(quiet, false)
    ->  format("OK.~n")
    ;   true
    ),
    perform_steps_(Ss, Done1, St).

perform_goals([], D, D).
perform_goals([G|Gs], D0, D) :-
    (   option(goals, true), \+ memberchk(G, [define_word(_, _)])
    ->  goal_line(G, GT), format("goal: ~w~n", [GT])
    ;   true
    ),
    (   run_goal(G)
    ->  ( counts_as_action(G) -> D1 is D0 + 1 ; D1 = D0 ),
        perform_goals(Gs, D1, D)
    ;   (   pragma_goal(G), pragma_failed_(R) -> reason_text(R, RT)
        ;   planner:last_failure(R) -> reason_text(R, RT)
        ;   RT = 'it could not be done'
        ),
        goal_english(G, E),
        (   option(quiet, false), \+ pragma_goal(G)
        ->  (   D0 > 0              % the planner's report said why
            ->  format("The steps before it were done; the rest were not.~n")
            ;   true
            )
        ;   D0 > 0
        ->  format("I could not ~w: ~w. The steps before it were done; the rest were not.~n", [E, RT])
        ;   format("I could not ~w: ~w.~n", [E, RT])
        ),
        fail
    ).

counts_as_action(G) :- \+ pragma_goal(G), \+ G = world, \+ G = world(_).

%   A goal that makes a clause a request the event memory keeps.
counts_as_request(G) :- counts_as_action(G), \+ no_rehearsal(G).

run_goal(G) :- pragma_goal(G), !, run_pragma_goal(G).
run_goal(rename(A, N)) :- !,              % the old name still works
    run_planner_goal(rename(A, N)), run_pragma_goal(note_alias(A, N)).
run_goal(G) :- run_planner_goal(G).

run_planner_goal(G) :-
    (   option(quiet, true), \+ memberchk(G, [world, help]), \+ G = world(_)
    ->  with_output_to(string(_), planner:G)
    ;   planner:G
    ).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -
   "?- Goal" lines: the thesis's users had the Prolog toplevel
   - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - */

%!  pragma_goal_text(+Text, -Status) is det.
%
%   Text (a string) is read as a term and called in module planner; the
%   answer is yes, no (with the planner's reason) or the error.  Halting
%   is refused (halt_guard/0): it would end rvg from inside a query.
pragma_goal_text(Text, Status) :-
    catch(term_string(Goal, Text), E, true),
    (   nonvar(E)
    ->  message_to_text(E, M), format("Prolog error: ~w~n", [M]), Status = failed
    ;   retractall(halt_refused_),
        setup_call_cleanup(assertz(in_user_goal_),
                           catch(( planner:Goal -> R0 = yes ; R0 = no ), E2, R0 = error(E2)),
                           retractall(in_user_goal_)),
        (   retract(halt_refused_) -> R = halted ; R = R0 ),
        (   R == halted
        ->  format("Prolog error: halt and exitsys would end rvg; say quit~n"), Status = failed
        ;   R == yes -> format("yes~n"), Status = ok
        ;   R == no
        ->  (   planner:last_failure(Why) -> format("no: ~w~n", [Why]) ; format("no~n") ),
            Status = failed
        ;   R = error(Err), message_to_text(Err, M2),
            format("Prolog error: ~w~n", [M2]), Status = failed
        )
    ),
    flush_output.

%   The halt guard is semantic: whatever a goal calls to halt (halt/0,1,
%   exitsys/0, a goal built at run time), the at_halt hook cancels it
%   while a "?-" goal runs, and halt then fails.
:- dynamic in_user_goal_/0, halt_refused_/0.
:- at_halt(halt_guard).

halt_guard :-
    (   in_user_goal_
    ->  assertz(halt_refused_),
        cancel_halt('halt would end rvg; say quit')
    ;   true
    ).

message_to_text(E, T) :-
    catch(( message_to_codes(E, Cs) -> string_codes(S, Cs) ; term_string(E, S) ), _, term_string(E, S)),
    split_string(S, "\n", "", [T0|_]), T = T0.

message_to_codes(E, Codes) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).
