#version 3.7;
// #fopen, #write, #read and #fclose: values written and read back; the handle is undefined as soon
// as a #read has taken the file's last item, which is how read loops end.
#fopen Out "golden_file_io.txt" write
#write (Out, 1.5, ",", <1, 2, 3>, ",", "\"text\"", ",", -2, "\n")
#fclose Out
#fopen In "golden_file_io.txt" read
#read (In, A, B)
#debug concat(str(A, 0, 2), " ", vstr(3, B, ",", 0, 1), "\n")
#ifdef (In) #debug "still open\n" #end
#read (In, C, D)
#debug concat(C, " ", str(D, 0, 0), "\n")
#ifndef (In) #debug "end of file\n" #end

// expect: 1.50 1.0,2.0,3.0
// expect: still open
// expect: text -2
// expect: end of file
