#version 3.7;
// The functions.inc library, each at one point (golden values from POV-Ray 3.7).
#include "functions.inc"
#declare P = <0.3, -0.7, 0.45>;
#debug concat("algbr_cyl1 ", str(f_algbr_cyl1(P.x, P.y, P.z, 1, 10, 1, 0.5, 30), 0, 6), "\n")  // expect: algbr_cyl1 0.251887
#debug concat("algbr_cyl2 ", str(f_algbr_cyl2(P.x, P.y, P.z, 1, 10, 0, 0, 0), 0, 6), "\n")  // expect: algbr_cyl2 -1.621300
#debug concat("algbr_cyl3 ", str(f_algbr_cyl3(P.x, P.y, P.z, 1, 10, 1, 0.2, 0), 0, 6), "\n")  // expect: algbr_cyl3 -0.556042
#debug concat("algbr_cyl4 ", str(f_algbr_cyl4(P.x, P.y, P.z, 1, 10, 0, 0, 0), 0, 6), "\n")  // expect: algbr_cyl4 -0.490400
#debug concat("bicorn ", str(f_bicorn(P.x, P.y, P.z, 0.50, 0.75), 0, 6), "\n")  // expect: bicorn -0.805050
#debug concat("bifolia ", str(f_bifolia(P.x, P.y, P.z, 0.50, 0.75), 0, 6), "\n")  // expect: bifolia -0.382934
#debug concat("blob ", str(f_blob(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25, 1.50), 0, 6), "\n")  // expect: blob -0.000019
#debug concat("blob2 ", str(f_blob2(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25), 0, 6), "\n")  // expect: blob2 0.116627
#debug concat("boy_surface ", str(f_boy_surface(P.x, P.y, P.z, 0.50, 0.75), 0, 6), "\n")  // expect: boy_surface -10.000000
#debug concat("comma ", str(f_comma(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: comma 0.520879
#debug concat("cross_ellipsoids ", str(f_cross_ellipsoids(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25), 0, 6), "\n")  // expect: cross_ellipsoids 0.529051
#debug concat("crossed_trough ", str(f_crossed_trough(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: crossed_trough 0.359113
#debug concat("cubic_saddle ", str(f_cubic_saddle(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: cubic_saddle 0.040000
#debug concat("cushion ", str(f_cushion(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: cushion 0.169922
#debug concat("devils_curve ", str(f_devils_curve(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: devils_curve 0.032222
#debug concat("devils_curve_2d ", str(f_devils_curve_2d(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25, 1.50, 1.75), 0, 6), "\n")  // expect: devils_curve_2d -0.263377
#debug concat("dupin_cyclid ", str(f_dupin_cyclid(P.x, P.y, P.z, 1, 2, 0.5, 0.3, 0.2, 1), 0, 6), "\n")  // expect: dupin_cyclid -10.000000
#debug concat("ellipsoid ", str(f_ellipsoid(P.x, P.y, P.z, 0.50, 0.75, 1.00), 0, 6), "\n")  // expect: ellipsoid 0.707549
#debug concat("enneper ", str(f_enneper(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: enneper 0.089524
#debug concat("flange_cover ", str(f_flange_cover(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25), 0, 6), "\n")  // expect: flange_cover -0.782641
#debug concat("folium_surface ", str(f_folium_surface(P.x, P.y, P.z, 0.50, 0.75, 1.00), 0, 6), "\n")  // expect: folium_surface 0.228500
#debug concat("folium_surface_2d ", str(f_folium_surface_2d(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25, 1.50, 1.75), 0, 6), "\n")  // expect: folium_surface_2d -1.642402
#debug concat("glob ", str(f_glob(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: glob -0.343617
#debug concat("heart ", str(f_heart(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: heart 0.023772
#debug concat("helical_torus ", str(f_helical_torus(P.x, P.y, P.z, 2.5, 3, 4, 0.1, 0.2, 0.3, 0.4, 1, 0.5, 0.2), 0, 6), "\n")  // expect: helical_torus 2.094697
#debug concat("helix1 ", str(f_helix1(P.x, P.y, P.z, 2, 5, 0.2, 1, 1, 0.5, 30), 0, 6), "\n")  // expect: helix1 0.224289
#debug concat("helix2 ", str(f_helix2(P.x, P.y, P.z, 0, 5, 0.3, 0.4, 1, 2, 0), 0, 6), "\n")  // expect: helix2 0.749725
#debug concat("hex_x ", str(f_hex_x(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: hex_x 0.756218
#debug concat("hex_y ", str(f_hex_y(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: hex_y 0.090192
#debug concat("hetero_mf ", str(f_hetero_mf(P.x, P.y, P.z, 0.5, 2, 5.5, 0.5, 1, 2), 0, 6), "\n")  // expect: hetero_mf 1.976937
#debug concat("hunt_surface ", str(f_hunt_surface(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: hunt_surface 10.000000
#debug concat("hyperbolic_torus ", str(f_hyperbolic_torus(P.x, P.y, P.z, 0.50, 0.75, 1.00), 0, 6), "\n")  // expect: hyperbolic_torus -0.128362
#debug concat("isect_ellipsoids ", str(f_isect_ellipsoids(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25), 0, 6), "\n")  // expect: isect_ellipsoids 0.629474
#debug concat("kampyle_of_eudoxus ", str(f_kampyle_of_eudoxus(P.x, P.y, P.z, 0.50, 0.75, 1.00), 0, 6), "\n")  // expect: kampyle_of_eudoxus -0.367512
#debug concat("kampyle_of_eudoxus_2d ", str(f_kampyle_of_eudoxus_2d(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25, 1.50, 1.75), 0, 6), "\n")  // expect: kampyle_of_eudoxus_2d -0.209195
#debug concat("klein_bottle ", str(f_klein_bottle(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: klein_bottle -1.456395
#debug concat("kummer_surface_v1 ", str(f_kummer_surface_v1(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: kummer_surface_v1 -0.172578
#debug concat("kummer_surface_v2 ", str(f_kummer_surface_v2(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25), 0, 6), "\n")  // expect: kummer_surface_v2 0.040247
#debug concat("lemniscate_of_gerono ", str(f_lemniscate_of_gerono(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: lemniscate_of_gerono -0.305300
#debug concat("lemniscate_of_gerono_2d ", str(f_lemniscate_of_gerono_2d(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25, 1.50, 1.75), 0, 6), "\n")  // expect: lemniscate_of_gerono_2d -0.404565
#debug concat("mesh1 ", str(f_mesh1(P.x, P.y, P.z, 1, 1, 1, 0.2, 2), 0, 6), "\n")  // expect: mesh1 1.288200
#debug concat("mitre ", str(f_mitre(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: mitre -0.065513
#debug concat("nodal_cubic ", str(f_nodal_cubic(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: nodal_cubic -0.819062
#debug concat("odd ", str(f_odd(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: odd 0.169922
#debug concat("ovals_of_cassini ", str(f_ovals_of_cassini(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25), 0, 6), "\n")  // expect: ovals_of_cassini -0.301680
#debug concat("paraboloid ", str(f_paraboloid(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: paraboloid -0.496250
#debug concat("parabolic_torus ", str(f_parabolic_torus(P.x, P.y, P.z, 0.50, 0.75, 1.00), 0, 6), "\n")  // expect: parabolic_torus -0.278216
#debug concat("ph ", str(f_ph(P.x, P.y, P.z), 0, 6), "\n")  // expect: ph 2.483772
#debug concat("pillow ", str(f_pillow(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: pillow -0.246647
#debug concat("piriform ", str(f_piriform(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: piriform 0.336800
#debug concat("piriform_2d ", str(f_piriform_2d(P.x, P.y, P.z, 1, 1, 1, 1, 1, 0.5, 20), 0, 6), "\n")  // expect: piriform_2d -0.387114
#debug concat("poly4 ", str(f_poly4(P.x, P.y, P.z, 0.1, 0.2, 0.3, 0.4, 0.5), 0, 6), "\n")  // expect: poly4 0.450983
#debug concat("polytubes ", str(f_polytubes(P.x, P.y, P.z, 5, 0.5, 0.1, 0.2, 0, 0), 0, 6), "\n")  // expect: polytubes 0.309974
#debug concat("quantum ", str(f_quantum(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: quantum 0.967493
#debug concat("quartic_paraboloid ", str(f_quartic_paraboloid(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: quartic_paraboloid -0.374553
#debug concat("quartic_saddle ", str(f_quartic_saddle(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: quartic_saddle -0.333547
#debug concat("quartic_cylinder ", str(f_quartic_cylinder(P.x, P.y, P.z, 0.50, 0.75, 1.00), 0, 6), "\n")  // expect: quartic_cylinder 0.063338
#debug concat("r ", str(f_r(P.x, P.y, P.z), 0, 6), "\n")  // expect: r 0.884590
#debug concat("ridge ", str(f_ridge(P.x, P.y, P.z, 2, 5.5, 0.5, 0.2, 0.5, 2), 0, 6), "\n")  // expect: ridge -0.048149
#debug concat("ridged_mf ", str(f_ridged_mf(P.x, P.y, P.z, 0.8, 2, 6, 1, 2, 2), 0, 6), "\n")  // expect: ridged_mf 1.571589
#debug concat("rounded_box ", str(f_rounded_box(P.x, P.y, P.z, 0.2, 1, 1.5, 2), 0, 6), "\n")  // expect: rounded_box -0.200001
#debug concat("sphere ", str(f_sphere(P.x, P.y, P.z, 1), 0, 6), "\n")  // expect: sphere -0.115410
#debug concat("spikes ", str(f_spikes(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25, 1.50), 0, 6), "\n")  // expect: spikes 1.468618
#debug concat("spikes_2d ", str(f_spikes_2d(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25), 0, 6), "\n")  // expect: spikes_2d -1.004475
#debug concat("spiral ", str(f_spiral(P.x, P.y, P.z, 0.3, 0.1, 1, 0, 0, 1), 0, 6), "\n")  // expect: spiral 0.613426
#debug concat("steiners_roman ", str(f_steiners_roman(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: steiners_roman -0.033525
#debug concat("strophoid ", str(f_strophoid(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25), 0, 6), "\n")  // expect: strophoid -0.168547
#debug concat("strophoid_2d ", str(f_strophoid_2d(P.x, P.y, P.z, 1, 1, 0.5, 1, 1, 0.2, 10), 0, 6), "\n")  // expect: strophoid_2d 0.287620
#debug concat("superellipsoid ", str(f_superellipsoid(P.x, P.y, P.z, 0.5, 0.8), 0, 6), "\n")  // expect: superellipsoid 0.210181
#debug concat("th ", str(f_th(P.x, P.y, P.z), 0, 6), "\n")  // expect: th 0.588003
#debug concat("torus ", str(f_torus(P.x, P.y, P.z, 1, 0.3), 0, 6), "\n")  // expect: torus 0.537159
#debug concat("torus2 ", str(f_torus2(P.x, P.y, P.z, 0.50, 0.75, 1.00), 0, 6), "\n")  // expect: torus2 0.269550
#debug concat("torus_gumdrop ", str(f_torus_gumdrop(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: torus_gumdrop -2.180075
#debug concat("umbrella ", str(f_umbrella(P.x, P.y, P.z, 0.50), 0, 6), "\n")  // expect: umbrella -0.115875
#debug concat("witch_of_agnesi ", str(f_witch_of_agnesi(P.x, P.y, P.z, 0.50, 0.75), 0, 6), "\n")  // expect: witch_of_agnesi 0.739875
#debug concat("witch_of_agnesi_2d ", str(f_witch_of_agnesi_2d(P.x, P.y, P.z, 0.50, 0.75, 1.00, 1.25, 1.50, 1.75), 0, 6), "\n")  // expect: witch_of_agnesi_2d 1.025260
#debug concat("noise3d ", str(f_noise3d(P.x, P.y, P.z), 0, 6), "\n")  // expect: noise3d 0.567308
#debug concat("noise_generator ", str(f_noise_generator(P.x, P.y, P.z, 2), 0, 6), "\n")  // expect: noise_generator 0.567308
