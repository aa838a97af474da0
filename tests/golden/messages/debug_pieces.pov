#version 3.7;
// #debug text is printed as is: several #debug directives may build one line, one string may hold
// several lines, and an empty line is printed as such.
#debug "one "
#debug "line"
#debug "\n"                               // expect: one line
#debug "first\nsecond\n"                  // expect: first
                                          // expect: second
#debug "\n"                               // expect:
#debug ""
#declare Message = "from an identifier\n";
#debug Message                            // expect: from an identifier
#debug concat("   leading blanks kept", "\n")     // expect:    leading blanks kept
