/* wedge_contact.h — where a sphere touches a wedge (thesis §7.1; docs/labsphere.md).
 *
 * A wedge is an immobile triangle (a, b, c) with unit normal n_p = (b − a) × (c − a) / |…|,
 * two-sided. For a sphere of radius R whose centre is x (given relative to a: x_a = x − a):
 *
 *   1. h = x_a · n_p; |h| >= R: no contact (the early exit of §7.1).
 *   2. The projection p = x_a − h n_p lies inside the triangle or on its border (each edge's
 *      (e × (p − start)) · n_p >= 0): face contact, normal sign(h) n_p (+n_p for h = 0),
 *      overlap R − |h|. From behind the plane (h < 0) the wedge pushes the other way.
 *   3. Otherwise the closest point q of the three edges (segments, so a corner when the
 *      projection falls beyond one: the vertex case §7.1 excludes by layout still gives the
 *      closest point), the first edge on a tie (ab, bc, ca): normal (x_a − q)/|x_a − q|,
 *      perpendicular to the edge unless q is a corner, overlap R − |x_a − q|. A centre exactly on
 *      an edge in the plane (|x_a − q| = 0 after rounding) falls back to the face contact.
 *
 * The arc where the triangle meets the outer boundary sphere needs no case: a sphere inside
 * the boundary cannot touch the triangle outside it (§7.1).
 * CPU reference: libcompute/simulators/labsphere/labsphere_reference.hpp (same operations).
 */
#ifndef VIPER_KERNELS_LABSPHERE_WEDGE_CONTACT_H
#define VIPER_KERNELS_LABSPHERE_WEDGE_CONTACT_H

/* Closest point to x on the segment from s to s + e (e != 0). */
inline float3 wedge_closest_on_segment(float3 x, float3 s, float3 e) {
    const float t = clamp(dot(x - s, e) / dot(e, e), 0.0f, 1.0f);
    return s + t * e;
}

/* Returns 1 and the unit normal (from the wedge to the centre) and overlap of a contact, else 0.
 * x_a = centre − a; ab = b − a; ac = c − a; normal = n_p. */
inline int wedge_contact(float3 x_a, float3 ab, float3 ac, float3 normal, float radius,
                         float3* contact_normal, float* overlap) {
    const float h = dot(x_a, normal);
    if (!(fabs(h) < radius))
        return 0;
    const float3 p = x_a - h * normal;
    const float3 bc = ac - ab;
    const float side_ab = dot(cross(ab, p), normal);
    const float side_bc = dot(cross(bc, p - ab), normal);
    const float side_ca = dot(cross(-ac, p - ac), normal);
    const float3 face_normal = h < 0.0f ? -normal : normal;
    if (side_ab >= 0.0f && side_bc >= 0.0f && side_ca >= 0.0f) {
        *contact_normal = face_normal;
        *overlap = radius - fabs(h);
        return 1;
    }
    const float3 zero = (float3)(0.0f);
    float3 q = wedge_closest_on_segment(x_a, zero, ab);
    float3 d = x_a - q;
    float best = dot(d, d);
    const float3 q_bc = wedge_closest_on_segment(x_a, ab, bc);
    const float3 d_bc = x_a - q_bc;
    if (dot(d_bc, d_bc) < best) {
        d = d_bc;
        best = dot(d_bc, d_bc);
    }
    const float3 q_ca = wedge_closest_on_segment(x_a, ac, -ac);
    const float3 d_ca = x_a - q_ca;
    if (dot(d_ca, d_ca) < best)
        d = d_ca;
    const float distance = length(d);
    if (!(distance < radius))
        return 0;
    if (distance == 0.0f) {
        *contact_normal = face_normal;
        *overlap = radius - fabs(h);
        return 1;
    }
    *contact_normal = d / distance;
    *overlap = radius - distance;
    return 1;
}

#endif /* VIPER_KERNELS_LABSPHERE_WEDGE_CONTACT_H */
