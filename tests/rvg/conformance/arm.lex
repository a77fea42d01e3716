% arm.lex: the lexicon of arm.syn (reference format, no extension).
macros_cat      % production lists shared by several words
  #ROLES  PMEND NGAP SUBJ OBJ LOCEND RELEND PMEND SUBJ OBJ LOCEND
  #NP     NP DET
  #PRED   PREDADJ ADJ
  #PLACE  DEST PREDPP
% #ROLES names PMEND, SUBJ, OBJ and LOCEND twice: after a relative clause
% closes, the noun phrase it interrupted takes its role before the same word.
entries
e the     cat #NP
e a       cat #NP
e that    cat RELC
e that    cat #NP
e it      cat NP PRON
e one     cat #NP          % "one cube"; a determiner first,
e one     cat NP NOUN      % then a noun: "the red one", "lift one"
e block   cat NOUN
e cube    cat NOUN
e box     cat NOUN
e table   cat NOUN
e arm     cat NOUN
e red     cat #ROLES #PRED
e green   cat #ROLES #PRED
e small   cat #ROLES #PRED
e open    cat #ROLES #PRED
e open    cat VERB
e lift	  cat VERB #ROLES BARE
e hold	  cat VERB #ROLES BARE
e put     cat PUT
e holds   cat #ROLES TVERB
e touches cat #ROLES TVERB
e is      cat COP #ROLES TCOP
e does    cat AUX
e what    cat WH
e on      cat PPMOD #ROLES #PLACE
e in      cat PPMOD #ROLES #PLACE
e and     cat ANDNP #ROLES ANDCL
e .       cat #ROLES TELL
e ?	  cat #ROLES ASK   