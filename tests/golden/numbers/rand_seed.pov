#version 3.7;
// seed(N) starts a pseudo-random stream; rand(Stream) gives its next number in [0, 1]. The sequence
// for a given seed is fixed, and separate streams do not disturb each other.
#declare R0 = seed(0);
#debug concat("seed(0):  ", str(rand(R0), 0, 10), " ", str(rand(R0), 0, 10), " ", str(rand(R0), 0, 10), "\n")   // expect: seed(0):  0.0000028743 0.4665636845 0.2490702288
#declare R42 = seed(42);
#declare A = seed(42);
#debug concat("seed(42): ", str(rand(R42), 0, 10), " ", str(rand(R42), 0, 10), " ", str(rand(R42), 0, 10), "\n") // expect: seed(42): 0.7235829112 0.3299792596 0.7557616704
#debug concat("again:    ", str(rand(A), 0, 10), " ", str(rand(A), 0, 10), "\n")   // expect: again:    0.7235829112 0.3299792596
#declare S1 = seed(12345);
#declare S2 = seed(12345);
#declare First = rand(S1);
#declare Other = rand(R0);
#declare Second = rand(S2);
#debug concat("streams independent: ", str((First = Second), 0, 0), "\n")   // expect: streams independent: 1
#declare Sum = 0;
#declare R7 = seed(7);
#for (I, 1, 1000)
  #declare Sum = Sum + rand(R7);
#end
#debug concat("sum of 1000 from seed(7): ", str(Sum, 0, 6), "\n")   // expect: sum of 1000 from seed(7): 484.778663
#debug concat("seed(-5) then seed(3.7): ", str(rand(seed(-5)), 0, 10), " ", str(rand(seed(3.7)), 0, 10), "\n")   // expect: seed(-5) then seed(3.7): 0.8900528701 0.2659728770
