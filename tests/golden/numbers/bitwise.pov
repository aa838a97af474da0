#version 3.7;
// bitwise_and/or/xor take two or more arguments, truncated to integers.
#debug concat(str(bitwise_and(12, 10), 0, 0), " ", str(bitwise_or(12, 10), 0, 0), " ", str(bitwise_xor(12, 10), 0, 0), "\n")   // expect: 8 14 6
#debug concat(str(bitwise_and(15, 7, 3), 0, 0), " ", str(bitwise_or(1, 2, 4, 8), 0, 0), " ", str(bitwise_xor(1, 3, 7), 0, 0), "\n")   // expect: 3 15 5
#debug concat(str(bitwise_and(12.9, 10.2), 0, 0), " ", str(bitwise_or(0.5, 2.7), 0, 0), "\n")   // expect: 8 2
#debug concat(str(bitwise_and(-1, 255), 0, 0), " ", str(bitwise_xor(-1, 0), 0, 0), "\n")       // expect: 255 -1
