#version 3.7;
// #local in the main scene file, outside any macro, is the same as #declare.
#local TopLocal = 42;
#macro Show()
  #debug concat("TopLocal=", str(TopLocal, 0, 0), "\n")
#end
Show()                              // expect: TopLocal=42
#declare TopLocal = TopLocal + 1;
Show()                              // expect: TopLocal=43
#local TopLocal = TopLocal + 1;
#debug concat("TopLocal=", str(TopLocal, 0, 0), "\n")   // expect: TopLocal=44
