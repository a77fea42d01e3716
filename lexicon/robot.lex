% robot.lex -- the lexicon of robot.syn: stems, semantic vectors, attributes.
%
% Reference format plus the extensions of docs/rvg-format.md:
%   semantic_features    the columns of the semantic ternary vectors
%   sem VECTOR           an entry's semantic vector; every word of a noun
%                        phrase must match the phrase's vector so far
%   attr KEY VALUE       what the word means to Pragma (task, colour ...)
%   morph noun|verb      the entry is a stem: parts, stacked, holding ...
%   class number|coord|name|file   token classes: 90, [8,0,0], part4,
%                        cell.svg (a file name: a '/' or an extension)
semantic_features red green blue yellow white black small medium large cube block thing arm gripper table
macros_cat
  #A      ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND ATTACH_PO ATTACH_OBJ ATTACH_Q
  #NOUN   NP NOUN
  #ADJ    NP ADJ ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND ATTACH_PO ATTACH_OBJ ATTACH_Q PADJ
  #PREP   ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND ATTACH_PO ATTACH_OBJ ATTACH_Q PREP
  #END    ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND ATTACH_PO ATTACH_OBJ ATTACH_Q CLOSE
  #AND    ANDNP ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND ATTACH_PO ATTACH_OBJ ATTACH_Q ANDCL
entries
% ---- verbs: attr task is what Interpret maps to a planner goal
e stack       cat ATTACH_Q VING VERB #NOUN morph verb morph noun attr task stack attr kind stack
e call        cat ATTACH_Q VING VERB attr task name
e name        cat VERB attr task name
e build       cat ATTACH_Q VING VERB attr task build
e make        cat VERB attr task build
e pile        cat VERB #NOUN morph verb morph noun attr task stack attr kind stack
e assemble    cat ATTACH_Q VING VERB morph verb attr task assemble
e put         cat ATTACH_Q VING VERB morph verb attr task put
e place       cat ATTACH_Q VING VERB morph verb attr task put
e set         cat ATTACH_Q VING VERB morph verb attr task set
e move        cat ATTACH_Q VING VERB morph verb attr task move
e bring       cat ATTACH_Q VING VERB morph verb attr task move
e carry       cat ATTACH_Q VING VERB morph verb attr task move
e fetch       cat ATTACH_Q VING VERB morph verb attr task fetch
e get         cat ATTACH_Q VING VERB morph verb attr task fetch
e grab        cat ATTACH_Q VING VERB morph verb attr task fetch
e take        cat ATTACH_Q VING VERB morph verb attr task fetch
e pick        cat ATTACH_Q VING VERB morph verb attr task fetch
e lift        cat ATTACH_Q VING VERB morph verb attr task fetch
e hold        cat ATTACH_Q VING VERB morph verb attr task fetch
e approach    cat ATTACH_Q VING VERB morph verb attr task approach
e go          cat ATTACH_OBJ PRT VERB attr task approach
e depart      cat VERB morph verb attr task depart
e raise       cat VERB morph verb attr task depart
e retract     cat VERB morph verb attr task depart
e rotate      cat ATTACH_Q VING VERB morph verb attr task rotate
e turn        cat ATTACH_Q VING VERB morph verb attr task rotate
e twist       cat ATTACH_Q VING VERB morph verb attr task rotate
e open        cat ATTACH_Q VING VERB morph verb attr task open
e close       cat ATTACH_Q VING VERB morph verb attr task close
e grip        cat ATTACH_Q VING VERB morph verb attr task grip
e grasp       cat ATTACH_Q VING VERB morph verb attr task grip
e release     cat ATTACH_Q VING VERB morph verb attr task release
e drop        cat ATTACH_Q VING VERB morph verb attr task release
e let         cat VERB attr task release
e remove      cat ATTACH_Q VING VERB morph verb attr task remove
e delete      cat VERB morph verb attr task remove
e insert      cat ATTACH_Q VING VERB morph verb attr task insert
e add         cat VERB morph verb attr task insert
e create      cat VERB morph verb attr task insert
e save        cat VERB morph verb attr task save
e record      cat VERB morph verb attr task save
e log         cat VERB morph verb attr task save
e trace       cat VERB morph verb attr task trace
e show        cat VERB morph verb attr task show
e draw        cat VERB morph verb attr task draw
e sketch      cat VERB morph verb attr task draw
e export      cat VERB morph verb attr task draw
e write       cat VERB morph verb attr task draw
e display     cat VERB morph verb attr task show
e list        cat VERB morph verb attr task show
e describe    cat VERB morph verb attr task show
e help        cat VERB attr task help
e connect     cat VERB morph verb attr task connect
e disconnect  cat VERB morph verb attr task disconnect
e mate        cat ATTACH_Q VING VERB morph verb attr task mate
e screw       cat ATTACH_Q VING VERB morph verb attr task mate
e fasten      cat ATTACH_Q VING VERB morph verb attr task fasten
e glue        cat ATTACH_Q VING VERB morph verb attr task fasten
e weld        cat ATTACH_Q VING VERB morph verb attr task fasten
e initialize  cat VERB morph verb attr task initialize
e initialise  cat VERB morph verb attr task initialize
e reset       cat VERB attr task initialize
e quit        cat VERB attr task quit
e exit        cat VERB attr task quit
e bye         cat VERB attr task quit
e stop        cat VERB morph verb attr task stop
% ---- the past (event memory): verbs of questions about what was done,
% and undo.  VING before VERB: after "did you" the verb is a question's
% (robot.syn's VING); at the start of a clause it is a command's.
% "find a block which is ...": choose a part (it is then "it"), no motion
e find        cat VERB attr task find
e undo        cat VERB attr task undo
e touch       cat ATTACH_Q VING morph verb attr task touch
e clear       cat ATTACH_Q VING VERB morph verb attr task clear
e clean       cat ATTACH_Q VING VERB morph verb attr task clear
% "before you started to clean it off": the start of an event is the event
% "clean it off": a particle after a question's object (second entry)
e off         cat #A QPRT attr prt off
e started_to  cat ATTACH_Q QPRT attr prt start
e began_to    cat ATTACH_Q QPRT attr prt start
e doing       cat ATTACH_Q VING attr task do
e done        cat ATTACH_Q VING attr task do
e did         cat QCOP #A COP attr q did attr tense past
e had         cat QCOP #A COP attr q had attr tense past
e was         cat QCOP #A COP RELCOP attr q was attr tense past
e were        cat QCOP #A COP RELCOP attr q was attr tense past
e have        cat QCOP #A COP attr q did attr tense past
e has         cat QCOP #A COP attr q did attr tense past
e since       cat SUB #A attr sub since
e we          cat NP PRON attr pron we
e began       cat ATTACH_Q VING attr task begin
e begin       cat ATTACH_Q VING morph verb attr task begin
e support     cat ATTACH_Q VING RELV morph verb attr task support
% "what does the box contain?", "a stack which contains ...": what is on it
e contain     cat ATTACH_Q VING RELV morph verb attr task contain
% "is it supported?", "what is the pyramid supported by?" (a question
% predicate; "by" with the question word as its object)
e supported   cat ATTACH_Q PADJ attr supported yes
e supported_by cat ATTACH_Q PADJ attr supported by
e why         cat WHY attr q why
e when        cat WHY attr q when
e before      cat SUB #A attr sub before
e after       cat SUB #A attr sub after
e while       cat SUB #A attr sub while
e you         cat NP PRON attr pron you
e back        cat ATTACH_OBJ PRT ATTACH_Q QPRT attr prt back
e do          cat QCOP ATTACH_Q COP attr q is
e do_not      cat NOT ATTACH_Q SNOT
e not         cat NOT ATTACH_Q NOTP
e dont        cat NOT ATTACH_Q SNOT
e please      cat POLITE
% indirect requests are commands; "can you" asks whether one could be done
e could_you   cat POLITE
e would_you   cat POLITE
e will_you    cat POLITE
e can_you_please cat POLITE
e kindly      cat POLITE
e can_you     cat CAN
% "can a pyramid support a pyramid?", "can the table pick up blocks?":
% a general question of what things can do (Pragma's capability rules)
e can         cat CAN
e be_supported_by cat ATTACH_Q VING attr task supported_by
e be_put_on   cat ATTACH_Q VING attr task supported_by
e be_stacked_on cat ATTACH_Q VING attr task supported_by
e are_you_able_to cat CAN
% the courtesies (Pragma answers them)
e there_are   cat CLAIM attr claim yes
e there_is    cat CLAIM attr claim yes
% "there were five blocks to the left of the box then": a claim about the
% world before the event last spoken of (the event memory)
e there_were  cat CLAIM attr claim past
e there_was   cat CLAIM attr claim past
e thank_you   cat SOCIAL attr social thanks
e thanks      cat SOCIAL attr social thanks
e thank_you_very_much cat SOCIAL attr social thanks
e hello       cat SOCIAL attr social hello
e hi          cat SOCIAL attr social hello
e good_morning cat SOCIAL attr social hello
e good_afternoon cat SOCIAL attr social hello
e good_evening cat SOCIAL attr social hello
% ---- particles
e up          cat ATTACH_OBJ PRT ATTACH_Q QPRT attr prt up
e down        cat ATTACH_OBJ PRT ATTACH_Q QPRT attr prt down
% ---- nouns (stems)
e part        cat #NOUN morph noun sem -arm..table attr kind part
e block       cat #NOUN morph noun sem -arm..table attr kind part
e object      cat #NOUN morph noun sem -arm..table attr kind part
e thing       cat #NOUN morph noun sem -arm..table attr kind part
e piece       cat #NOUN morph noun sem -arm..table attr kind part
e one         cat #NOUN morph noun sem -arm..table attr kind part
e cube        cat #NOUN morph noun sem -arm..table +cube -block attr kind part attr shape cube
e brick       cat #NOUN morph noun sem -arm..table -cube +block attr kind part attr shape block
% SHRDLU's shapes (tests/worlds/shrdlu.pl): a part's shape attribute
e pyramid     cat #NOUN morph noun sem -arm..table -cube -block attr kind part attr shape pyramid
e box         cat #NOUN morph noun sem -arm..table -cube -block attr kind part attr shape box
e arm         cat #NOUN morph noun sem -red..thing +arm -gripper -table attr kind arm
e gripper     cat #NOUN morph noun sem -red..arm +gripper -table attr kind gripper
e hand        cat #NOUN morph noun sem -red..arm +gripper -table attr kind gripper
e grip        cat #NOUN sem -red..arm +gripper -table attr kind gripper
e robot       cat #NOUN morph noun sem -red..thing +arm -gripper -table attr kind arm
e table       cat #NOUN morph noun sem -red..gripper +table attr kind table
e world       cat #NOUN attr kind world
e cell        cat #NOUN attr kind world
e scene       cat #NOUN attr kind world
e picture     cat #NOUN morph noun attr kind picture
e drawing     cat #NOUN morph noun attr kind picture
e image       cat #NOUN morph noun attr kind picture
e diagram     cat #NOUN morph noun attr kind picture
e move        cat #NOUN morph noun attr kind moves
e motion      cat #NOUN morph noun attr kind moves
e speed       cat #NOUN attr kind speed
e colour      cat #NOUN attr kind colour
e color       cat #NOUN attr kind colour
e shape       cat #NOUN attr kind shape
e size        cat #NOUN attr kind size
e position    cat #NOUN attr kind place
e location    cat #NOUN attr kind place
e top         cat #NOUN attr kind top
e word        cat #NOUN morph noun attr kind words
e definition  cat #NOUN morph noun attr kind words
e help        cat #NOUN attr kind help
e prolog      cat #NOUN attr kind prolog
% ---- adjectives: colour, size (semantic vectors exclude each other)
e red         cat #ADJ sem -red..black +red attr colour red
e green       cat #ADJ sem -red..black +green attr colour green
e blue        cat #ADJ sem -red..black +blue attr colour blue
e yellow      cat #ADJ sem -red..black +yellow attr colour yellow
e white       cat #ADJ sem -red..black +white attr colour white
e black       cat #ADJ sem -red..black +black attr colour black
e small       cat #ADJ sem -small..large +small attr size small
e little      cat #ADJ sem -small..large +small attr size small
e tiny        cat #ADJ sem -small..large +small attr size small
e medium      cat #ADJ sem -small..large +medium attr size medium
e big         cat #ADJ sem -small..large +large attr size large
e large       cat #ADJ sem -small..large +large attr size large
% comparatives without "than" ("a bigger one": than "it", or the held part)
e bigger      cat NP ADJ attr cmp bigger_than
e larger      cat NP ADJ attr cmp bigger_than
e smaller     cat NP ADJ attr cmp smaller_than
e littler     cat NP ADJ attr cmp smaller_than
e taller      cat NP ADJ attr cmp taller_than
e shorter     cat NP ADJ attr cmp shorter_than
e wider       cat NP ADJ attr cmp wider_than
e narrower    cat NP ADJ attr cmp narrower_than
% superlatives: the part of the phrase's set with the most or least
e biggest     cat NP ADJ attr sup biggest
e largest     cat NP ADJ attr sup biggest
e smallest    cat NP ADJ attr sup smallest
e littlest    cat NP ADJ attr sup smallest
e tiniest     cat NP ADJ attr sup smallest
e tallest     cat NP ADJ attr sup tallest
e highest     cat NP ADJ attr sup tallest
e shortest    cat NP ADJ attr sup shortest
e lowest      cat NP ADJ attr sup shortest
e widest      cat NP ADJ attr sup widest
e narrowest   cat NP ADJ attr sup narrowest
e longest     cat NP ADJ attr sup longest
e many        cat ADJ attr q many
e other       cat ADJ attr other yes
e there       cat EXIST ATTACH_Q PADJ attr kind there
% ---- determiners and pronouns
e the         cat DECL NP DET attr det the
e a           cat DECL NP DET attr det a
e an          cat DECL NP DET attr det a
e any         cat NP DET attr det a
e some        cat NP DET attr det a
e this        cat NP DET attr det the
e it          cat NP PRON attr pron it
% "them": the last set mentioned or answered (also after "at least one of")
e them        cat NP PRON NOUN attr pron them
e they        cat NP PRON attr pron them
% anything, something: any part; nothing: no part
e anything    cat NP PRON attr pron any
e something   cat NP PRON attr pron any
e nothing     cat NP PRON attr pron nothing
% quantifiers: all (every, each), both (exactly two), some (at least
% one), none; Pragma reads attr det
e all         cat NP DET attr det all
e all_the     cat NP DET attr det all
e all_of      cat NP DET attr det all
e all_of_the  cat NP DET attr det all
e every       cat NP DET attr det all
e each        cat NP DET attr det all
e each_of     cat NP DET attr det all
e each_of_the cat NP DET attr det all
e both        cat NP DET attr det both
e both_the    cat NP DET attr det both
e both_of     cat NP DET attr det both
e both_of_the cat NP DET attr det both
e at_least_one_of     cat NP DET attr det some
e at_least_one_of_the cat NP DET attr det some
e one_of      cat NP DET attr det some
e one_of_the  cat NP DET attr det some
% "either a green cube or a pyramid": one part of either phrase's (only
% in "stack up ..."; Pragma refuses an "or" without "either")
e either_a    cat NP DET attr det either
e either_an   cat NP DET attr det either
e either_the  cat NP DET attr det either
e or          cat #AND attr conj or
e none_of     cat NP DET attr det none
e none_of_the cat NP DET attr det none
e no          cat NP DET attr det none
% "than the one you are holding": the part in the gripper
e the_one_you_are_holding  cat NP PRON attr pron held
e the_one_you_hold         cat NP PRON attr pron held
% "the thing that supports it" in a relative clause: what holds up the
% part the clause is about (a part, or the table)
e the_thing_that_supports_it  cat NP PRON attr pron supporter
e the_thing_which_supports_it cat NP PRON attr pron supporter
e the_one_that_supports_it    cat NP PRON attr pron supporter
e the_part_you_are_holding cat NP PRON attr pron held
% "the one which I told you to pick up": the part of the last request
% that was to pick one up (the event memory)
e the_one_which_i_told_you_to_pick_up cat NP PRON attr pron told_fetch
e the_one_that_i_told_you_to_pick_up  cat NP PRON attr pron told_fetch
e the_one_i_told_you_to_pick_up       cat NP PRON attr pron told_fetch
e the_one_i_asked_you_to_pick_up      cat NP PRON attr pron told_fetch
e itself      cat NP PRON attr pron it
e me          cat NP PRON attr pron me
e i           cat DECL NP PRON attr pron me
e mine        cat NP PRON attr pron mine
% ownership: "I own part3", "do I own anything on part3?"
e own         cat ATTACH_Q VING attr task own
e owns        cat ATTACH_Q VING attr task own
% ---- prepositions
e on          cat #PREP attr prep on
e onto        cat #PREP attr prep on
e on_top_of   cat #PREP attr prep on_top_of
% anywhere up the pile (on, or on something that is on ...)
e above       cat #PREP attr prep above
e over        cat #PREP attr prep above
e upon        cat #PREP attr prep on
% "which cube is sitting on the table?": a posture verb with "on" is "on"
e sitting_on   cat #PREP attr prep on
e resting_on   cat #PREP attr prep on
e standing_on  cat #PREP attr prep on
e lying_on     cat #PREP attr prep on
e at          cat #PREP attr prep at
e to          cat #PREP attr prep to
e in          cat #PREP attr prep in
e into        cat #PREP attr prep to
e with        cat #PREP attr prep with
e by          cat #PREP attr prep by
e under       cat #PREP attr prep under
e beneath     cat #PREP attr prep under
e below       cat #PREP attr prep under
e underneath  cat #PREP attr prep under
e from        cat #PREP attr prep from
e off         cat #PREP attr prep from
e of          cat #PREP attr prep of
% places, in the robot's frame (prolog/relations.pl: y is the robot's left)
e to_the_left_of   cat #PREP attr prep left_of
e on_the_left_of   cat #PREP attr prep left_of
e left_of          cat #PREP attr prep left_of
e to_the_right_of  cat #PREP attr prep right_of
e on_the_right_of  cat #PREP attr prep right_of
e right_of         cat #PREP attr prep right_of
e in_front_of      cat #PREP attr prep in_front_of
e behind           cat #PREP attr prep behind
e in_back_of       cat #PREP attr prep behind
e next_to          cat #PREP attr prep next_to
e beside           cat #PREP attr prep next_to
e alongside        cat #PREP attr prep next_to
e near             cat #PREP attr prep near
e near_to          cat #PREP attr prep near
e close_to         cat #PREP attr prep near
% comparisons (prolog/relations.pl: size is volume, width the shorter side)
e bigger_than      cat #PREP attr prep bigger_than
e larger_than      cat #PREP attr prep bigger_than
e smaller_than     cat #PREP attr prep smaller_than
e littler_than     cat #PREP attr prep smaller_than
e taller_than      cat #PREP attr prep taller_than
e higher_than      cat #PREP attr prep taller_than
e shorter_than     cat #PREP attr prep shorter_than
e lower_than       cat #PREP attr prep shorter_than
e wider_than       cat #PREP attr prep wider_than
e narrower_than    cat #PREP attr prep narrower_than
e thinner_than     cat #PREP attr prep narrower_than
e longer_than      cat #PREP attr prep longer_than
e as_big_as        cat #PREP attr prep as_big_as
e as_large_as      cat #PREP attr prep as_big_as
e as_tall_as       cat #PREP attr prep as_tall_as
e as_high_as       cat #PREP attr prep as_tall_as
e as_wide_as       cat #PREP attr prep as_wide_as
e as          cat #PREP attr prep as
% ---- numbers, coordinates, names, units
class number  cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND ATTACH_PO ATTACH_OBJ ATTACH_Q NUMBER
class coord   cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND ATTACH_PO ATTACH_OBJ ATTACH_Q COORD
% a quoted word after a determiner is a noun being defined: a "steeple" is ...
class name    cat DECL ATTACH_OBJ OBJ2 NP NAME NOUN
% a word no entry spells: a name ("call part3 superblock") or a noun being
% defined ("a tower is a stack of three parts"); Pragma says "I don't know
% the word" when it is neither (tokens carry the spelling suggestions)
class new     cat DECL ATTACH_OBJ OBJ2 NP NAME NOUN attr new yes
class file    cat NP NAME attr kind file
% number words: attr value is what Pragma reads
e two         cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NP DET NUMBER attr value 2
e three       cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NP DET NUMBER attr value 3
e four        cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NP DET NUMBER attr value 4
e five        cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NP DET NUMBER attr value 5
e six         cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NP DET NUMBER attr value 6
e seven       cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NP DET NUMBER attr value 7
e eight       cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NP DET NUMBER attr value 8
e nine        cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NP DET NUMBER attr value 9
e ten         cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NP DET NUMBER attr value 10
e zero        cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NUMBER attr value 0
e fifteen     cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NUMBER attr value 15
e thirty      cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NUMBER attr value 30
e forty_five  cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NUMBER attr value 45
e sixty       cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NUMBER attr value 60
e ninety      cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NUMBER attr value 90
e one_hundred_eighty cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NUMBER attr value 180
e half        cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND NUMBER attr value 0.5
e degree      cat UNIT morph noun attr unit degree
e inch        cat UNIT attr unit inch
e inches      cat UNIT attr unit inch
% ---- conjunctions, relative clauses, naming
e and         cat #AND attr conj and
e ,           cat #AND attr conj and
e then        cat #A ANDCL POLITE attr conj then
% "... then.": at the time spoken of, at the end of a question or claim
e then        cat #A QPRT attr prt then
e now         cat #A QPRT attr prt now
% "I own blocks which are not red, but I don't own ...": "but" joins
% clauses as "and" does (the contrast is the user's, not the world's)
e but         cat ATTACH_PO ATTACH_OBJ ATTACH_Q RELAND ATTACH_PO ATTACH_OBJ ATTACH_Q RELEND ATTACH_PO ATTACH_OBJ ATTACH_Q ANDCL POLITE attr conj and
e called      cat CALLED
e named       cat CALLED
e that        cat RELC #A
e which       cat RELC #A WHDET attr q which
e who         cat RELC #A
% ---- question words and the copula
e what        cat WHAT WHDET attr q what
e where       cat WHAT attr q where
e how         cat WHAT WHDET attr q how
e is          cat QCOP #A COP RELCOP attr q is
e are         cat QCOP #A COP RELCOP attr q is
e does        cat QCOP #A COP attr q is
% ---- second entries for the past (event memory): "did you do that?"
% The first entries (do: NOT, that: RELC) stay first, so every older
% sentence reads as before.
e do          cat ATTACH_Q VING morph verb attr task do
e that        cat NP PRON attr pron that
% "that cube": a demonstrative determiner, the part last spoken of when
% it fits, else as "the" (third entry: relative "that" stays first)
e that        cat NP DET attr det that
% ---- the end
e .           cat #END
e ?           cat #END
