// Without a #version directive, version still reads 3.7 (POV-Ray only warns after parsing).
#debug concat("version ", str(version, 0, 3), "\n")     // expect: version 3.700
