#version 3.7;
// The float built-ins a function may call.
#declare N = function { min(x, y, z) + max(x, y, z)*10 + mod(x, y)*100 + int(-2.5) + floor(-2.5)*1000 }
#debug concat(str(N(5, 3, 1), 0, 3), "\n")  // expect: -2751.000
#declare T = function { sin(x) + cos(x)*2 + tan(x)*3 + atan2(y, z) + sqrt(y) + exp(z) + ln(y) + log(y) }
#debug concat(str(T(0.5, 2, 1), 0, 6), "\n")  // expect: 10.107319
#declare H = function { asin(x) + acos(x) + atan(x) + sinh(x) + cosh(x) + tanh(x) + asinh(x) + atanh(x) + acosh(y) }
#debug concat(str(H(0.5, 2, 0), 0, 6), "\n")  // expect: 6.492758
#declare R = function { pow(x, 2) + pow(x, 0.5) + degrees(y) + radians(z) + abs(-x) + ceil(-x/3) }
#debug concat(str(R(4, 1, 180), 0, 6), "\n")  // expect: 81.437372
#declare M = function { select(x, 1, 2, 3) + select(x, 10, 20) }
#debug concat(str(M(-1, 0, 0), 0, 3), " ", str(M(0, 0, 0), 0, 3), " ", str(M(1, 0, 0), 0, 3), "\n")  // expect: 11.000 22.000 23.000
#declare S = function(n) { sum(i, 1, n, i*i) }
#debug concat(str(S(4), 0, 3), " ", str(S(0), 0, 3), "\n")  // expect: 30.000 0.000
#declare P = function(n) { prod(i, 1, n, i) + sum(i, 1, 2, sum(j, 1, 3, i*j)) }
#debug concat(str(P(5), 0, 3), "\n")  // expect: 138.000
#declare C = function { pi + clock + div(x, y) }
#debug concat(str(C(7, 2, 0), 0, 6), "\n")  // expect: 6.141593
