#version 3.7;
// Macro parameters of any type, bound by value for expressions; a macro with no parameters still
// needs its parentheses.
#macro Describe(Name, Count, Where)
  #debug concat(Name, ": ", str(Count, 0, 1), " at <", vstr(3, Where, ", ", 0, 1), ">\n")
#end
Describe("apples", 3, <1, 2, 3>)                  // expect: apples: 3.0 at <1.0, 2.0, 3.0>
Describe(concat("pe", "ars"), 2 + 3 * 4, x * 2)   // expect: pears: 14.0 at <2.0, 0.0, 0.0>
#declare Here = <4, 5, 6>;
Describe("here", -1, Here)                        // expect: here: -1.0 at <4.0, 5.0, 6.0>
#macro NoArgs()
  #debug "no arguments\n"
#end
NoArgs()                                          // expect: no arguments
#declare Name = "global Name";
Describe("param shadows global", 0, 0)            // expect: param shadows global: 0.0 at <0.0, 0.0, 0.0>
#debug concat(Name, "\n")                         // expect: global Name
