#version 3.7;
// concat joins two or more strings: literals, identifiers and string functions.
#declare Name = "World";
#debug concat("Hello, ", Name, "!\n")                            // expect: Hello, World!
#debug concat("a", "b", "c", "d", "e", "f", "\n")                // expect: abcdef
#debug concat(concat("nest", "ed"), " ", strupr("up"), "\n")     // expect: nested UP
#declare Acc = "";
#for (I, 1, 5)
  #declare Acc = concat(Acc, str(I, 0, 0));
#end
#debug concat(Acc, "\n")                                         // expect: 12345
#debug concat("", "only the empty string before", "", "\n")      // expect: only the empty string before
