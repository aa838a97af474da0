// Objects placed by transformations, macros and loops: scale, rotate (x, then y, then z), translate,
// matrix and transform blocks, on spheres and planes, and on the camera and a light.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }

#declare Unit = sphere { <0, 0, 0>, 1 }
#declare Lift = transform { translate <0, 0.5, 0> }

#macro Ring(Count, Radius, Size, Tint)
  #local I = 0;
  #while (I < Count)
    object { Unit
      scale <Size, Size * 0.5, Size>
      translate <Radius, 0, 0>
      rotate <0, 360 * I / Count, 0>
      transform Lift
      pigment { color Tint * (0.5 + 0.5 * I / Count) }
    }
    #local I = I + 1;
  #end
#end

camera {
  location <0, 5, -9>
  look_at <0, 0.5, 0>
  angle 45
  rotate <0, 20, 0>
}
light_source { <0, 0, 0> color rgb 1 translate <-4, 9, -6> }
light_source { <6, 4, -2>, rgb <0.3, 0.3, 0.4> }

plane { y, 0 pigment { color rgb <0.7, 0.7, 0.65> } }
plane { z, 0 rotate <-30, 0, 0> translate <0, 0, 6> pigment { rgb <0.4, 0.5, 0.7> } }

Ring(12, 3, 0.45, <1, 0.4, 0.2>)
Ring(7, 1.6, 0.35, <0.2, 0.6, 1>)

#for (K, 0, 2)
  sphere { 0, 0.5
    matrix < 1, 0, 0,
             0.5 * K, 1, 0,
             0, 0, 1,
             0, 0.5, 0 >
    scale <1, 1 + K / 2, 1>
    translate <(K - 1) * 1.1, 0, -0.5>
    pigment { rgb <0.9, 0.9, 0.3> }
    finish { ambient 0.2 diffuse 0.7 }
  }
#end
