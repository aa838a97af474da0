#version 3.7;
// Macros may call themselves; each invocation has its own locals and parameters.
#macro Factorial(N)
  #if (N <= 1)
    1
  #else
    (N * Factorial(N - 1))
  #end
#end
#debug concat("5! = ", str(Factorial(5), 0, 0), "\n")     // expect: 5! = 120
#debug concat("10! = ", str(Factorial(10), 0, 0), "\n")   // expect: 10! = 3628800
#macro Fib(N, Result)
  #if (N < 2)
    #declare Result = N;
  #else
    #local A = 0;
    #local B = 0;
    Fib(N - 1, A)
    Fib(N - 2, B)
    #declare Result = A + B;
  #end
#end
#declare F = 0;
Fib(12, F)
#debug concat("Fib(12) = ", str(F, 0, 0), "\n")           // expect: Fib(12) = 144
#macro Countdown(N)
  #local Mine = N;
  #if (N > 0)
    Countdown(N - 1)
  #end
  #debug concat(str(Mine, 0, 0), ",")
#end
Countdown(4)
#debug "end\n"                                             // expect: 0,1,2,3,4,end
