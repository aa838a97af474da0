#version 3.7;
// Radiosity under an even sky: every gathering ray meets the glowing dome (the spheres are
// no_radiosity, unseen by radiosity's rays), so each sample is the dome's colour whatever the order
// and placing of the samples, and POV-Ray renders it the same way each time. What it shows: ambient
// is dropped, the gathered light times diffuse takes its place, with brightness and gray_threshold
// applied, beside a light source's direct diffuse light; `diffuse A, B` gathers behind the surface
// too (the thin panel, lit from behind by the dome); the glowing medium is left out of the gathering
// (no `media on`), so the spheres near it do not pick up its glow.
global_settings {
  assumed_gamma 1
  radiosity {
    count 20
    error_bound 1.0
    recursion_limit 1
    brightness 0.8
    gray_threshold 0.5
  }
}

camera { location <0, 1.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 6, -3> color rgb 0.6 }

// The dome: light of its own, no diffuse, so it gathers nothing itself.
sphere { 0, 30 hollow pigment { rgb <1.0, 0.6, 0.3> } finish { emission 1 diffuse 0 ambient 0 } }

sphere { <-1.4, 0.8, 0>, 0.8 no_radiosity pigment { rgb 1 } finish { ambient 0.5 diffuse 0.7 } }
sphere { <0.4, 0.8, 0.6>, 0.8 no_radiosity pigment { rgb <0.3, 0.8, 0.4> } finish { diffuse 0.4 } }
box { <1.0, 0.0, -1.4>, <2.2, 1.2, -0.2> no_radiosity rotate y*20 pigment { rgb <0.2, 0.4, 1.0> } finish { diffuse 0.9 } }
box { <-2.6, 0.0, 1.2>, <-1.2, 2.2, 1.21> no_radiosity pigment { rgb <1, 1, 0.8> } finish { diffuse 0.2, 0.6 } }
sphere { <0.9, 2.1, 0.8>, 0.6 hollow pigment { rgbt 1 } finish { diffuse 0 ambient 0 } interior { media { emission <0.4, 0.4, 0.8> } } }
