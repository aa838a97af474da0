#version 3.7;
// substr(S, P, L): L characters of S from position P (1-based).
#macro S(Text) #debug concat("[", Text, "]\n") #end
S(substr("ABCDEFGHI", 4, 2))      // expect: [DE]
S(substr("ABCDEFGHI", 1, 9))      // expect: [ABCDEFGHI]
S(substr("ABCDEFGHI", 9, 1))      // expect: [I]
S(substr("ABCDEFGHI", 1, 1))      // expect: [A]
S(substr("ABCDEFGHI", 3, 0))      // expect: []
S(substr("ABCDEFGHI", 2.9, 3.9))  // expect: [BCD]
#declare Word = "scene";
S(substr(Word, strlen(Word) - 2, 3))   // expect: [ene]
