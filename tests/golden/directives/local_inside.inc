// Included by include_local.pov.
#local IncLocal = 100;
#declare IncGlobal = IncLocal + 1;
#local Shadow = "include's";
#debug concat("inside: Shadow=", Shadow, " IncLocal=", str(IncLocal, 0, 0), "\n")
#declare Counter = Counter + 1;
