#version 3.7;
// A macro ending in the name of its own #local array returns the array, though the macro's scope
// (and the array's name) end as the value is read. A subscript cannot follow the call.
#macro Table(N)
  #local A = array[N + 1][2]
  #local I = 0;
  #while (I <= N)
    #local A[I][0] = I;
    #local A[I][1] = 10 * I;
    #local I = I + 1;
  #end
  A
#end
#macro Use(N)
  #declare T = Table(N)
  #debug concat(str(dimension_size(T, 1), 0, 0), " by ", str(dimension_size(T, 2), 0, 0), "\n")   // expect: 4 by 2
  #debug concat("last ", str(T[N][1], 0, 0), "\n")   // expect: last 30
#end
Use(3)
#declare E = Table(2)[1][1];   // expect error: 20:22
