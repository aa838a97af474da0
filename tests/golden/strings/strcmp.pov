#version 3.7;
// strcmp(S1, S2): 0 when equal, negative when S1 sorts first, positive otherwise.
#macro Sign(A) select(A, -1, 0, 1) #end
#macro P(A, B) #debug concat("strcmp(\"", A, "\", \"", B, "\") sign ", str(Sign(strcmp(A, B)), 0, 0), "\n") #end
P("abc", "abc")     // expect: strcmp("abc", "abc") sign 0
P("abc", "abd")     // expect: strcmp("abc", "abd") sign -1
P("abd", "abc")     // expect: strcmp("abd", "abc") sign 1
P("abc", "abcd")    // expect: strcmp("abc", "abcd") sign -1
P("B", "a")         // expect: strcmp("B", "a") sign -1
P("", "a")          // expect: strcmp("", "a") sign -1
#debug concat(str(strcmp("a", "c"), 0, 0), " ", str(strcmp("c", "a"), 0, 0), " ", str(strcmp("same", "same"), 0, 0), "\n")   // expect: -2 2 0
