#version 3.7;
// strlen, strupr and strlwr; only letters change case.
#debug concat(str(strlen(""), 0, 0), " ", str(strlen("abc"), 0, 0), " ", str(strlen("a\nb"), 0, 0), "\n")  // expect: 0 3 3
#debug concat(strupr("Hello There! 123 xyz"), "\n")      // expect: HELLO THERE! 123 XYZ
#debug concat(strlwr("Hello There! 123 XYZ"), "\n")      // expect: hello there! 123 xyz
#declare Original = "MiXeD";
#declare Upper = strupr(Original);
#debug concat(Original, " ", Upper, " ", strlwr(Upper), "\n")   // expect: MiXeD MIXED mixed
#debug concat(str(strlen(concat("abc", "de")), 0, 0), "\n")     // expect: 5
