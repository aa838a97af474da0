#version 3.7;
// A macro whose body is an expression works like a function: its tokens are parsed where it is
// called. Without outer parentheses the caller's operators bind into the body.
#macro Sum(A, B) (A + B) #end
#macro SumBare(A, B) A + B #end
#debug concat(str(Sum(1, 2) * 10, 0, 0), "\n")             // expect: 30
#debug concat(str(SumBare(1, 2) * 10, 0, 0), "\n")         // expect: 21
#macro Mid(P1, P2) ((P1 + P2) / 2) #end
#debug concat(vstr(3, Mid(<0, 0, 0>, <2, 4, 6>), ",", 0, 1), "\n")   // expect: 1.0,2.0,3.0
#macro Greeting(Who) concat("hello, ", Who) #end
#debug concat(Greeting("world"), "\n")                     // expect: hello, world
#macro Square(X)
  #local Result = X * X;
  Result
#end
#declare Nine = Square(3);
#debug concat(str(Nine, 0, 0), " ", str(Square(Square(2)), 0, 0), "\n")   // expect: 9 16
