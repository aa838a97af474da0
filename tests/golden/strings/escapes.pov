#version 3.7;
// Escape sequences in string literals.
#debug "quote: \" backslash: \\ single: \'\n"                 // expect: quote: " backslash: \ single: '
#debug "tab:[\t]\n"                                            // expect: tab:[	]
#debug "two\nlines\n"                                          // expect: two
                                                               // expect: lines
#debug concat("\u0041\u0062", "\n")                            // expect: Ab
#macro Codes(S)
  #local Out = "";
  #for (I, 1, strlen(S))
    #local Out = concat(Out, " ", str(asc(substr(S, I, 1)), 0, 0));
  #end
  #debug concat("codes:", Out, "\n")
#end
Codes("\a\b\f\n\r\t\v\\\'\"")                                  // expect: codes: 7 8 12 10 13 9 11 92 39 34
#debug concat(str(strlen("\\n"), 0, 0), " ", str(strlen("\n"), 0, 0), "\n")   // expect: 2 1
#debug "a single quote ' needs no escape\n"                    // expect: a single quote ' needs no escape
