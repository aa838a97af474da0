#version 3.7;
// Strings compare with < <= = >= > != in ASCII order, inside parentheses.
#declare S = "ABC";
#debug concat(str((S < "ABD"), 0, 0), str((S <= "ABC"), 0, 0), str((S = "ABC"), 0, 0),
              str((S >= "ABD"), 0, 0), str((S > "AB"), 0, 0), str((S != "abc"), 0, 0), "\n")   // expect: 111011
#if (S = "ABC") #debug "equal\n" #end                         // expect: equal
#if ("a" > "B") #debug "lower case sorts after upper case\n" #end   // expect: lower case sorts after upper case
#if (concat("A", "BC") = S) #debug "functions compare too\n" #end   // expect: functions compare too
#if ("" < "a") #debug "empty sorts first\n" #end              // expect: empty sorts first
