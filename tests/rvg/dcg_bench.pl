/*  dcg_bench.pl -- the robot grammar as the DCG a Prolog user would write.

    Same coverage as lexicon/robot.syn + robot.lex (syntax only), over the
    same tokens: rvg-c's bench_rvg writes the tokenized corpus (one
    sentence per line, coordinates already joined, a final "."), and this
    program times phrase/2 on each token list for about a second and
    prints words/s and ns/word, for `make bench` to set beside the RVG
    figures.  Morphology is a table lookup here too (the stems' inflected
    forms are listed), so both sides do the same work per word.  The
    lexicon is first-argument indexed facts, and splitting each line into
    its tokens is timed with the parse (bench_rvg times its tokenizer too),
    so that the comparison is against the DCG a Prolog user would write.

    usage: swipl -q -g main -t halt dcg_bench.pl TOKENS [ACCEPTED]

    The DCG mirrors the robot grammar as it stood when it was written; the
    grammar has grown since (statements, places, quantities, the past), so
    the DCG rejects part of today's corpus.  Timing a fast rejection
    against a full RVG parse would flatter neither side, so only the
    sentences the DCG accepts are timed, and with ACCEPTED their numbers
    (1-based, in TOKENS order) are written there, one per line, so that
    `make bench` times rvg on exactly those sentences for the ratio.
*/
:- use_module(library(readutil)).
:- use_module(library(lists)).

main :-
    current_prolog_flag(argv, [File|Rest]),
    read_file_to_string(File, S, []),
    split_string(S, "\n", "", Lines0),
    exclude(==(""), Lines0, AllLines),
    maplist(line_tokens, AllLines, AllSents),
    length(AllSents, N),
    findall(I-L-T, ( nth1(I, AllLines, L), nth1(I, AllSents, T), phrase(sentence, T) ), Acc),
    length(Acc, Ok),
    findall(L, member(_-L-_, Acc), Lines),
    findall(T, member(_-_-T, Acc), Sents),
    (   Rest = [Out|_]
    ->  setup_call_cleanup(open(Out, write, O),
                           forall(member(I-_-_, Acc), format(O, "~d~n", [I])), close(O))
    ;   true
    ),
    foldl([T,A0,A]>>(length(T,L), A is A0+L), Sents, 0, Words),
    get_time(T0),
    bench_loop(Lines, T0, 0, Rounds, T1),
    Secs is T1 - T0,
    WPS is Words*Rounds/Secs,
    NS is Secs*1e9/(Words*Rounds),
    format("dcg    swipl     ~d sentences (~d parse, those timed) ~0f words/s ~0f ns/word~n", [N, Ok, WPS, NS]).

%   Each round splits every line into its tokens and parses them: the
%   tokenizing is timed here as it is on the RVG side.
bench_loop(Lines, T0, R0, R, T) :-
    forall(member(Line, Lines), ( line_tokens(Line, Toks), ignore(phrase(sentence, Toks)) )),
    R1 is R0+1,
    get_time(Now),
    (   Now - T0 >= 1.0 -> R = R1, T = Now ; bench_loop(Lines, T0, R1, R, T) ).

line_tokens(Line, Toks) :-
    split_string(Line, " ", " ", Parts0),
    exclude(==(""), Parts0, Parts),
    maplist([P,A]>>atom_string(A, P), Parts, Toks).

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - the grammar - - */

sentence --> rclause, more_clauses, end.
end --> ['.'] ; ['?'].
more_clauses --> conj_clause, rclause, more_clauses.
more_clauses --> [].
conj_clause --> [','], [then].
conj_clause --> [and] ; [','] ; [then].

rclause --> neg, polite, imperative.
rclause --> question.
neg --> [W], { neg(W) }, neg.
neg --> [].
polite --> [please] ; [].

imperative --> [V], { verb(V) }, particle, args.
particle --> [W], { particle(W) } ; [].
args --> np_list, particle, complements.
args --> complements.
np_list --> np, more_nps.
more_nps --> [W], { conj(W) }, np, more_nps.
more_nps --> [].
complements --> complement, complements.
complements --> [].
complement --> [P], { prep(P) }, pobj.
complement --> number, unit.
complement --> coord.
pobj --> np ; number, unit ; coord.
number --> [N], { atom(N), atom_number(N, _) }.
number --> [N], { number_word(N) }.
coord --> [C], { atom(C), sub_atom(C, 0, 1, _, '[') }.
unit --> [U], { unit(U) } ; [].

np --> np_core, np_mods.
np_core --> [D], { det(D) }, adjs, [N], { noun(N) }.
np_core --> adjs1, [N], { noun(N) }.
np_core --> [N], { name_word(N) }.
np_core --> [P], { pron(P) }.
adjs --> [A], { adj(A) }, adjs.
adjs --> [].
adjs1 --> adjs.
np_mods --> [W], { called(W) }, [N], { name_word(N) }, np_mods.
np_mods --> [R], { relpro(R) }, [C], { cop(C) }, rel_pred.
np_mods --> [].
rel_pred --> [P], { prep(P) }, pobj.
rel_pred --> [A], { adj(A) }.

question --> [W], { wh(W) }, [C], { cop(C) }, q_rest.
question --> [W], { whdet(W) }, q_noun, [C], { cop(C) }, q_rest.
question --> [C], { cop(C) }, [there], np, q_pred.
question --> [C], { cop(C) }, np, q_pred.
q_noun --> adjs, [N], { noun(N) }.
q_rest --> np, q_pred.
q_rest --> q_pred.
q_pred --> [P], { prep(P) }, pobj.
q_pred --> [A], { adj(A) }.
q_pred --> [there].
q_pred --> [V], { ving(V) }, opt_np.
q_pred --> [].
opt_np --> np ; [].

/* - - - - - - - - - - - - - - - - - - - - - - - - - - - the lexicon - - */

%   lexicon(Category, Words) becomes one fact Category(Word) per word, so
%   that a lookup is the first-argument index, as a Prolog user would
%   write a lexicon, not a scan of a list.
term_expansion(lexicon(C, Ws), Facts) :-
    findall(F, ( member(W, Ws), F =.. [C, W] ), Facts).

lexicon(verb, [stack,pile,assemble,put,place,set,move,bring,carry,fetch,get,grab,take,
    pick,lift,hold,approach,go,depart,raise,retract,rotate,turn,twist,open,close,grip,grasp,
    release,drop,let,remove,delete,insert,add,create,save,record,log,trace,show,display,list,
    describe,help,connect,disconnect,mate,screw,fasten,glue,weld,initialize,initialise,reset,
    quit,exit,bye,stop]).
lexicon(neg, [do,not,dont]).
lexicon(particle, [up,down,go]).
lexicon(noun, [part,parts,block,blocks,object,objects,thing,things,piece,pieces,one,ones,
    cube,cubes,brick,bricks,arm,gripper,hand,grip,robot,table,world,move,moves,motion,motions,
    speed,colour,color,shape,size,position,location,top,help]).
lexicon(adj, [red,green,blue,yellow,white,black,small,little,tiny,medium,big,large,many,other]).
lexicon(det, [the,a,an,any,some,this,how,which,what]).
lexicon(pron, [it,itself,me]).
lexicon(prep, [on,onto,on_top_of,upon,at,to,in,into,with,by,under,beneath,below,
    underneath,from,off,of]).
lexicon(unit, [degree,degrees,inch,inches]).
lexicon(conj, [and,',']).
lexicon(called, [called,named]).
lexicon(relpro, [that,which,who]).
lexicon(cop, [is,are,does]).
lexicon(wh, [what,where]).
lexicon(whdet, [which,what,how]).
lexicon(ving, [holding]).
lexicon(number_word, [two,three,four,five,six,seven,eight,nine,ten,zero,fifteen,thirty,
    forty_five,sixty,ninety,one_hundred_eighty,half]).
name_word(W) :-
    atom(W),
    (   sub_atom(W, 0, 1, _, Q), memberchk(Q, ['''', '"'])
    ->  true
    ;   atom_codes(W, [C|Cs]), code_type(C, alpha),
        member(D, Cs), code_type(D, digit), !
    ).
