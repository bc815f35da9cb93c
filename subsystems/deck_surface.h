#pragma once
/// The deck: the plane z = 0 up to the bow edge at x = bow_x, then rounded
/// down with radius R: z_d(x) = −(x − bow_x)²/(2R) (a parabola to second
/// order), so that tyres roll off the bow instead of dropping off a step.
namespace catapult {

struct DeckSurface {
    double bow_x = 110.0;
    double bow_radius = 2.0;

    double height(double x) const {
        if (x <= bow_x) return 0.0;
        const double e = x - bow_x;
        return -e * e / (2.0 * bow_radius);
    }
    double slope(double x) const {
        if (x <= bow_x) return 0.0;
        return -(x - bow_x) / bow_radius;
    }
};

}  // namespace catapult
