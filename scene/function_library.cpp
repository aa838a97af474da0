#include "scene/function_library.h"

namespace povtrace {

namespace {

// Library functions not written yet give 0 and say so through InternalFunction::supported.
double notYet(double*) { return 0.0; }

}  // namespace

const std::vector<InternalFunction>& internalFunctions() {
    static const std::vector<InternalFunction> table = {
        {"f_algbr_cyl1", 8, notYet, false},  // 0
        {"f_algbr_cyl2", 8, notYet, false},  // 1
        {"f_algbr_cyl3", 8, notYet, false},  // 2
        {"f_algbr_cyl4", 8, notYet, false},  // 3
        {"f_bicorn", 5, notYet, false},  // 4
        {"f_bifolia", 5, notYet, false},  // 5
        {"f_blob", 8, notYet, false},  // 6
        {"f_blob2", 7, notYet, false},  // 7
        {"f_boy_surface", 5, notYet, false},  // 8
        {"f_comma", 4, notYet, false},  // 9
        {"f_cross_ellipsoids", 7, notYet, false},  // 10
        {"f_crossed_trough", 4, notYet, false},  // 11
        {"f_cubic_saddle", 4, notYet, false},  // 12
        {"f_cushion", 4, notYet, false},  // 13
        {"f_devils_curve", 4, notYet, false},  // 14
        {"f_devils_curve_2d", 9, notYet, false},  // 15
        {"f_dupin_cyclid", 9, notYet, false},  // 16
        {"f_ellipsoid", 6, notYet, false},  // 17
        {"f_enneper", 4, notYet, false},  // 18
        {"f_flange_cover", 7, notYet, false},  // 19
        {"f_folium_surface", 6, notYet, false},  // 20
        {"f_folium_surface_2d", 9, notYet, false},  // 21
        {"f_glob", 4, notYet, false},  // 22
        {"f_heart", 4, notYet, false},  // 23
        {"f_helical_torus", 13, notYet, false},  // 24
        {"f_helix1", 10, notYet, false},  // 25
        {"f_helix2", 10, notYet, false},  // 26
        {"f_hex_x", 4, notYet, false},  // 27
        {"f_hex_y", 4, notYet, false},  // 28
        {"f_hetero_mf", 9, notYet, false},  // 29
        {"f_hunt_surface", 4, notYet, false},  // 30
        {"f_hyperbolic_torus", 6, notYet, false},  // 31
        {"f_isect_ellipsoids", 7, notYet, false},  // 32
        {"f_kampyle_of_eudoxus", 6, notYet, false},  // 33
        {"f_kampyle_of_eudoxus_2d", 9, notYet, false},  // 34
        {"f_klein_bottle", 4, notYet, false},  // 35
        {"f_kummer_surface_v1", 4, notYet, false},  // 36
        {"f_kummer_surface_v2", 7, notYet, false},  // 37
        {"f_lemniscate_of_gerono", 4, notYet, false},  // 38
        {"f_lemniscate_of_gerono_2d", 9, notYet, false},  // 39
        {"f_mesh1", 8, notYet, false},  // 40
        {"f_mitre", 4, notYet, false},  // 41
        {"f_nodal_cubic", 4, notYet, false},  // 42
        {"f_odd", 4, notYet, false},  // 43
        {"f_ovals_of_cassini", 7, notYet, false},  // 44
        {"f_paraboloid", 4, notYet, false},  // 45
        {"f_parabolic_torus", 6, notYet, false},  // 46
        {"f_ph", 3, notYet, false},  // 47
        {"f_pillow", 4, notYet, false},  // 48
        {"f_piriform", 4, notYet, false},  // 49
        {"f_piriform_2d", 10, notYet, false},  // 50
        {"f_poly4", 8, notYet, false},  // 51
        {"f_polytubes", 9, notYet, false},  // 52
        {"f_quantum", 4, notYet, false},  // 53
        {"f_quartic_paraboloid", 4, notYet, false},  // 54
        {"f_quartic_saddle", 4, notYet, false},  // 55
        {"f_quartic_cylinder", 6, notYet, false},  // 56
        {"f_r", 3, notYet, false},  // 57
        {"f_ridge", 9, notYet, false},  // 58
        {"f_ridged_mf", 9, notYet, false},  // 59
        {"f_rounded_box", 7, notYet, false},  // 60
        {"f_sphere", 4, notYet, false},  // 61
        {"f_spikes", 8, notYet, false},  // 62
        {"f_spikes_2d", 7, notYet, false},  // 63
        {"f_spiral", 9, notYet, false},  // 64
        {"f_steiners_roman", 4, notYet, false},  // 65
        {"f_strophoid", 7, notYet, false},  // 66
        {"f_strophoid_2d", 10, notYet, false},  // 67
        {"f_superellipsoid", 5, notYet, false},  // 68
        {"f_th", 3, notYet, false},  // 69
        {"f_torus", 5, notYet, false},  // 70
        {"f_torus2", 6, notYet, false},  // 71
        {"f_torus_gumdrop", 4, notYet, false},  // 72
        {"f_umbrella", 4, notYet, false},  // 73
        {"f_witch_of_agnesi", 5, notYet, false},  // 74
        {"f_witch_of_agnesi_2d", 9, notYet, false},  // 75
        {"f_noise3d", 3, notYet, false},  // 76
        {"f_pattern", 3, notYet, false},  // 77
        {"f_noise_generator", 4, notYet, false},  // 78
    };
    return table;
}

}  // namespace povtrace
