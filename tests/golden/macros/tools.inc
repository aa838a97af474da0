// Included by macro_in_include.pov: defines macros and a file-local value used while included.
#local IncludeOnly = 3;
#macro Triple(X) (X * 3) #end
#macro Describe(S)
  #local Text = concat("[", S, "]");
  #debug concat(Text, "\n")
#end
#debug concat("Triple inside the include: ", str(Triple(IncludeOnly), 0, 0), "\n")
