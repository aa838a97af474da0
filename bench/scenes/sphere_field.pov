// bench: a field of Count spheres (10000 unless Declare=Count=N says otherwise) on a plane, seen at a
// low angle so that rays cross many cells of the kd-tree; shadows from two lights.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (Count) #declare Count = 10000; #end
#declare Side = int(sqrt(Count));
#declare Rows = int(Count / Side);

camera { location <0, 6, -12> look_at <0, 0, 8> angle 60 }
light_source { <-30, 60, -40> color rgb 0.8 }
light_source { <40, 30, -10> color rgb 0.4 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 scale 2 } finish { diffuse 0.8 } }

#declare Spacing = 60 / Side;
#declare Seed = seed(7);
#declare I = 0;
#while (I < Count)
  #declare X = mod(I, Side);
  #declare Z = div(I, Side);
  #declare R = Spacing * (0.2 + 0.25 * rand(Seed));
  sphere { <(X - Side / 2) * Spacing, R, (Z - Rows / 2) * Spacing + 30>, R
    pigment { rgb <rand(Seed), rand(Seed), rand(Seed)> }
    finish { phong 0.6 phong_size 40 } }
  #declare I = I + 1;
#end
