#version 3.7;
// A macro whose body ends in `Value;` hands the ';' to the declaration that called it: the #local
// still lands in the caller's scope, not in the macro's. A float's declaration takes a second ';'
// right after the first, or after the #end of the macro that gave the first.
#macro Pick(A)
  #local More = 1;
  #while (More)
    #local More = 0;
  #end
  #if (A)
    <1, 2, 3>;
  #else
    <0, 0, 0>;
  #end
#end
#macro Caller()
  #local Got = Pick(1)
  #debug concat("in caller ", vstr(3, Got, ",", 0, 0), "\n")   // expect: in caller 1,2,3
  #local Again = Pick(0)
  #debug concat("again ", vstr(3, Again, ",", 0, 0), "\n")   // expect: again 0,0,0
#end
#macro Plain() 5; #end
#declare P = Plain();
Caller()
#declare F = 1;;
#debug "two semicolons after a float\n"   // expect: two semicolons after a float
