// height_field: flat triangles, smooth normals, a water level and a CSG cut (inside test), from a
// 24x16 grey map written by shapes_height_field.py; and the function form, sampled at parse time.
#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <0, 3.2, -4.2> look_at <0, 0.2, 0> angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 4, -3> color rgb 0.4 shadowless }
background { color rgb <0.15, 0.2, 0.3> }
plane { y, -0.01 pigment { checker color rgb 0.8 color rgb 0.4 scale 0.5 } }

height_field {
    pgm "shapes_height_field.pgm"
    translate <-0.5, 0, -0.5> scale <2.4, 1, 1.6> translate <-1.35, 0, 0.3>
    pigment { color rgb <0.9, 0.6, 0.3> }
    finish { diffuse 0.8 specular 0.3 }
}

height_field {
    pgm "shapes_height_field.pgm"
    smooth
    water_level 0.1
    translate <-0.5, 0, -0.5> scale <2.4, 1.2, 1.6> rotate y * 30 translate <1.3, 0, 0.1>
    pigment { color rgb <0.4, 0.8, 0.5> }
    finish { diffuse 0.8 specular 0.5 roughness 0.02 }
}

// The inside test: the part of a sphere under the field.
intersection {
    sphere { <0, 0.35, -1.6> 0.45 }
    height_field {
        pgm "shapes_height_field.pgm"
        translate <-0.5, 0, -0.5> scale <1, 0.8, 1> translate <0, 0, -1.6>
    }
    pigment { color rgb <0.5, 0.6, 1> }
}

// The function form: a float function over 32 x 12 points, its last row at z = 0.
height_field {
    function 32, 12 { 0.35 + 0.25 * sin(x * 9) * cos(y * 4) }
    smooth
    translate <-0.5, 0, -0.5> scale <3.6, 0.5, 0.9> translate <0, 0, 1.6>
    pigment { color rgb <0.8, 0.8, 0.9> }
    finish { diffuse 0.8 specular 0.4 }
}
