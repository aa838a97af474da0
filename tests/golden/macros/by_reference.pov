#version 3.7;
// A parameter given as a lone identifier (or array element) is passed by reference: assigning the
// parameter inside the macro, with #declare and even with #local, changes the caller's identifier at
// once. Any other expression (even +V, V+0 or (V)) is a copy.
#macro Bump(P)
  #declare P = P + 1;
#end
#declare V = 5;
Bump(V)
#debug concat("Bump(V): V=", str(V, 0, 0), "\n")         // expect: Bump(V): V=6
Bump(+V)
#debug concat("Bump(+V): V=", str(V, 0, 0), "\n")        // expect: Bump(+V): V=6
Bump(V + 0)
#debug concat("Bump(V + 0): V=", str(V, 0, 0), "\n")     // expect: Bump(V + 0): V=6
Bump((V))
#debug concat("Bump((V)): V=", str(V, 0, 0), "\n")       // expect: Bump((V)): V=6
#macro SetLocal(P)
  #local P = 100;
#end
SetLocal(V)
#debug concat("#local P: V=", str(V, 0, 0), "\n")        // expect: #local P: V=100
#macro Watch(P)
  #declare P = 1;
  #debug concat("inside: V=", str(V, 0, 0), "\n")        // expect: inside: V=1
#end
Watch(V)
#macro Forget(P)
  #undef P
#end
Forget(V)
#ifdef (V) #debug "#undef P leaves V defined\n" #end   // expect: #undef P leaves V defined
#macro Swap(A, B)
  #local Tmp = A;
  #declare A = B;
  #declare B = Tmp;
#end
#declare First = "first";
#declare Second = "second";
Swap(First, Second)
#debug concat(First, " ", Second, "\n")                  // expect: second first
#macro Outer(Q)
  Bump(Q)
#end
#declare W = 10;
Outer(W)
#debug concat("through two macros: W=", str(W, 0, 0), "\n")   // expect: through two macros: W=11
#declare Arr = array[2] {1, 2}
Bump(Arr[1])
#debug concat("Bump(Arr[1]): Arr[1]=", str(Arr[1], 0, 0), "\n")   // expect: Bump(Arr[1]): Arr[1]=3
