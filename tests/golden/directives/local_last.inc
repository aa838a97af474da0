// The last statement of local_last.pov's include: a #local whose value ends with the file.
#local LastItem = sphere { 0, 1 }