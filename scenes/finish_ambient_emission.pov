// Finish terms without highlights: ambient as a float and as a colour (both scaled by ambient_light),
// emission (which ambient_light does not scale), diffuse with brilliance above and below 1, and
// POV-Ray's default finish (ambient 0.1, diffuse 0.6) on the floor and the left sphere.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <1, 0.85, 0.7> }
camera { location <0, 2.2, -8> look_at <0, 1.4, 0> }
light_source { <-6, 9, -7> color rgb 1 }
background { color rgb <0.15, 0.2, 0.3> }
plane { y, 0 pigment { color rgb 0.7 } }
#declare Red = pigment { color rgb <0.9, 0.25, 0.15> };
// Back row: ambient and emission.
sphere { <-3.3, 2.7, 2.5>, 0.75 pigment { Red } }
sphere { <-1.1, 2.7, 2.5>, 0.75 pigment { Red } finish { ambient 0.5 } }
sphere { < 1.1, 2.7, 2.5>, 0.75 pigment { Red } finish { ambient rgb <0.1, 0.4, 0.7> diffuse 0.4 } }
sphere { < 3.3, 2.7, 2.5>, 0.75 pigment { Red } finish { ambient 0 emission rgb <0.2, 0.5, 0.3> diffuse 0.5 } }
// Front row: diffuse and brilliance.
sphere { <-3.3, 0.75, 0>, 0.75 pigment { Red } finish { diffuse 0.9 } }
sphere { <-1.1, 0.75, 0>, 0.75 pigment { Red } finish { diffuse 0.9 brilliance 0.3 } }
sphere { < 1.1, 0.75, 0>, 0.75 pigment { Red } finish { diffuse 0.9 brilliance 3 } }
sphere { < 3.3, 0.75, 0>, 0.75 pigment { Red } finish { ambient 0.2 emission 0.3 diffuse 0.7 brilliance 8 } }
