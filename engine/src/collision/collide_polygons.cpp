// Polygon-polygon manifold (Section 8.1): the separating axis test over both polygons' face normals,
// including the skin; then the face of least penetration is the reference face, the most anti-parallel face
// of the other polygon is the incident edge, and the incident edge is clipped to the reference face's side
// planes, keeping at most 2 points. Contact IDs name the reference face and incident vertices so that the
// points keep their identity while the polygons slide.
#include "polygon_collision.h"
#include "tumble/polygon_shape.h"

#if defined(__SSE2__) || defined(_M_X64)
#define TUMBLE_HAVE_SSE2 1
#include <emmintrin.h>
#endif

namespace tumble {

namespace {

// The largest separation of poly2 from the face planes of poly1, and which face gives it. Stops at the first face
// that separates by more than `enough`: the caller only needs to know that the polygons are apart, and most
// contacts of the broad phase's fat boxes are (a drum's or a pile's neighbours).
//
// With SSE2 (and WebAssembly SIMD128) the distances of poly2's vertices from one face are found four at a time. Each
// lane computes n.x * (v2.x - v1.x) + n.y * (v2.y - v1.y), the scalar loop's Dot(n, v2 - v1) operation for
// operation, and a minimum does not depend on the order it is taken in, so both give the same bits (lanes with
// no vertex repeat vertex 0, which changes no minimum).
float FindMaxSeparation(int32_t* edgeIndex, const PolygonShape* poly1, const Transform& xf1, const PolygonShape* poly2,
                        const Transform& xf2, float enough) {
    const int32_t count1 = poly1->m_count;
    const int32_t count2 = poly2->m_count;
    const Vec2* n1s = poly1->m_normals;
    const Vec2* v1s = poly1->m_vertices;
    const Vec2* v2s = poly2->m_vertices;
    // Work in poly2's frame so its vertices need no transform.
    const Transform xf = MulT(xf2, xf1);

#if TUMBLE_HAVE_SSE2
    __m128 x0, y0, x1, y1;
    if (count2 == 4) {
        // A box, the common case: its vertices' x and y straight from the (x, y) pairs.
        const __m128 a = _mm_loadu_ps(&v2s[0].x), b = _mm_loadu_ps(&v2s[2].x);
        x0 = _mm_shuffle_ps(a, b, _MM_SHUFFLE(2, 0, 2, 0));
        y0 = _mm_shuffle_ps(a, b, _MM_SHUFFLE(3, 1, 3, 1));
        x1 = x0;
        y1 = y0;
    } else {
        alignas(16) float xs[maxPolygonVertices], ys[maxPolygonVertices];
        for (int32_t j = 0; j < maxPolygonVertices; ++j) {
            const Vec2& v = v2s[j < count2 ? j : 0];
            xs[j] = v.x;
            ys[j] = v.y;
        }
        x0 = _mm_load_ps(xs);
        y0 = _mm_load_ps(ys);
        x1 = _mm_load_ps(xs + 4);
        y1 = _mm_load_ps(ys + 4);
    }
    static_assert(maxPolygonVertices == 8, "two quads of vertices");
#endif

    int32_t bestIndex = 0;
    float maxSeparation = -3.4028235e38f;
    for (int32_t i = 0; i < count1; ++i) {
        const Vec2 n = Mul(xf.q, n1s[i]);
        const Vec2 v1 = Mul(xf, v1s[i]);
#if TUMBLE_HAVE_SSE2
        const __m128 nx = _mm_set1_ps(n.x), ny = _mm_set1_ps(n.y);
        const __m128 px = _mm_set1_ps(v1.x), py = _mm_set1_ps(v1.y);
        __m128 d = _mm_add_ps(_mm_mul_ps(nx, _mm_sub_ps(x0, px)), _mm_mul_ps(ny, _mm_sub_ps(y0, py)));
        if (count2 > 4)
            d = _mm_min_ps(d, _mm_add_ps(_mm_mul_ps(nx, _mm_sub_ps(x1, px)), _mm_mul_ps(ny, _mm_sub_ps(y1, py))));
        d = _mm_min_ps(d, _mm_shuffle_ps(d, d, _MM_SHUFFLE(1, 0, 3, 2)));
        d = _mm_min_ps(d, _mm_shuffle_ps(d, d, _MM_SHUFFLE(2, 3, 0, 1)));
        const float si = _mm_cvtss_f32(d);
#else
        float si = 3.4028235e38f;
        for (int32_t j = 0; j < count2; ++j) {
            const float sij = Dot(n, v2s[j] - v1);
            if (sij < si) si = sij;
        }
#endif
        if (si > maxSeparation) {
            maxSeparation = si;
            bestIndex = i;
            if (si > enough) break;
        }
    }
    *edgeIndex = bestIndex;
    return maxSeparation;
}

// The edge of poly2 most anti-parallel to reference face edge1 of poly1: the index of its first vertex.
int32_t FindIncidentEdge(const PolygonShape* poly1, const Transform& xf1, int32_t edge1, const PolygonShape* poly2,
                         const Transform& xf2) {
    const int32_t count2 = poly2->m_count;
    const Vec2 normal1 = MulT(xf2.q, Mul(xf1.q, poly1->m_normals[edge1]));

    int32_t index = 0;
    float minDot = 3.4028235e38f;
    for (int32_t i = 0; i < count2; ++i) {
        const float dot = Dot(normal1, poly2->m_normals[i]);
        if (dot < minDot) {
            minDot = dot;
            index = i;
        }
    }
    return index;
}

// The features a manifold's clip starts from: the reference face edge1 of poly1 (B when flip), and the incident
// edge i1 of poly2.
struct Features {
    bool flip = false;
    int32_t edge1 = 0;
    int32_t incident = 0;
};

// Clips incident edge `features.incident` of poly2 to reference face `features.edge1` of poly1 (poly1 is B when
// features.flip) and keeps the points up to `margin` apart beyond the skins. IDs name the reference face and
// incident vertices (a clipped point: the side plane's vertex and the incident edge), always stored as
// (A feature, B feature). With `world`, also the manifold's world form (WorldManifold::Initialize's formulas
// from the clip points themselves).
void ClipFaces(Manifold* manifold, WorldManifold* world, const PolygonShape* polyA, const Transform& xfA,
               const PolygonShape* polyB, const Transform& xfB, const Features& features, float margin) {
    const PolygonShape* poly1 = features.flip ? polyB : polyA;
    const PolygonShape* poly2 = features.flip ? polyA : polyB;
    const Transform& xf1 = features.flip ? xfB : xfA;
    const Transform& xf2 = features.flip ? xfA : xfB;
    const float totalRadius = polyA->m_radius + polyB->m_radius;
    const float cutoff = totalRadius + margin; // points up to margin apart are kept (speculative)
    manifold->pointCount = 0;
    manifold->type = features.flip ? Manifold::e_faceB : Manifold::e_faceA;
    const int32_t edge1 = features.edge1;
    const int32_t count2 = poly2->m_count;
    const int32_t i1 = features.incident;
    const int32_t i2 = i1 + 1 < count2 ? i1 + 1 : 0;
    ClipVertex incidentEdge[2];
    incidentEdge[0].v = Mul(xf2, poly2->m_vertices[i1]);
    incidentEdge[0].id.cf.indexA = static_cast<uint8_t>(edge1);
    incidentEdge[0].id.cf.indexB = static_cast<uint8_t>(i1);
    incidentEdge[0].id.cf.typeA = ContactFeature::e_face;
    incidentEdge[0].id.cf.typeB = ContactFeature::e_vertex;
    incidentEdge[1].v = Mul(xf2, poly2->m_vertices[i2]);
    incidentEdge[1].id.cf.indexA = static_cast<uint8_t>(edge1);
    incidentEdge[1].id.cf.indexB = static_cast<uint8_t>(i2);
    incidentEdge[1].id.cf.typeA = ContactFeature::e_face;
    incidentEdge[1].id.cf.typeB = ContactFeature::e_vertex;

    const int32_t count1 = poly1->m_count;
    const int32_t iv1 = edge1;
    const int32_t iv2 = edge1 + 1 < count1 ? edge1 + 1 : 0;
    Vec2 v11 = poly1->m_vertices[iv1];
    Vec2 v12 = poly1->m_vertices[iv2];

    // The face's unit normal is the polygon's own (outward, the edge v11 -> v12 turned clockwise); the tangent
    // runs along the edge.
    const Vec2 localNormal = poly1->m_normals[edge1];
    const Vec2 planePoint = 0.5f * (v11 + v12);

    const Vec2 normal = Mul(xf1.q, localNormal);
    const Vec2 tangent = Cross(1.0f, normal);
    v11 = Mul(xf1, v11);
    v12 = Mul(xf1, v12);

    // The reference face's plane and its two side planes (widened by the skins).
    const float frontOffset = Dot(normal, v11);
    const float sideOffset1 = -Dot(tangent, v11) + totalRadius;
    const float sideOffset2 = Dot(tangent, v12) + totalRadius;

    ClipVertex clipPoints1[2];
    ClipVertex clipPoints2[2];
    if (ClipSegmentToLine(clipPoints1, incidentEdge, -tangent, sideOffset1, iv1) < 2) return;
    if (ClipSegmentToLine(clipPoints2, clipPoints1, tangent, sideOffset2, iv2) < 2) return;

    manifold->localNormal = localNormal;
    manifold->localPoint = planePoint;

    // A world point lies midway between the surfaces: from the clip point (on poly2's core) out by half of
    // (poly1's skin - poly2's skin - its distance from the face).
    const float radius1 = poly1->m_radius, radius2 = poly2->m_radius;
    int32_t pointCount = 0;
    for (int32_t i = 0; i < maxManifoldPoints; ++i) {
        const float separation = Dot(normal, clipPoints2[i].v) - frontOffset;
        if (separation > cutoff) continue;
        if (world != nullptr) {
            world->points[pointCount] = clipPoints2[i].v + (0.5f * (radius1 - radius2 - separation)) * normal;
            world->separations[pointCount] = separation - totalRadius;
        }
        ManifoldPoint& cp = manifold->points[pointCount];
        cp.localPoint = MulT(xf2, clipPoints2[i].v);
        cp.normalImpulse = 0.0f;
        cp.tangentImpulse = 0.0f;
        cp.id = clipPoints2[i].id;
        if (features.flip) {
            const ContactFeature cf = cp.id.cf;
            cp.id.cf.indexA = cf.indexB;
            cp.id.cf.indexB = cf.indexA;
            cp.id.cf.typeA = cf.typeB;
            cp.id.cf.typeB = cf.typeA;
        }
        ++pointCount;
    }
    manifold->pointCount = pointCount;
    if (world != nullptr) world->normal = features.flip ? -normal : normal; // from A to B
}

// The vertex pair (a, b) as an edge of a polygon of `count` vertices: its first vertex, or -1 when they are not
// neighbours.
int32_t EdgeOf(int32_t a, int32_t b, int32_t count) {
    if (b == (a + 1) % count) return a;
    if (a == (b + 1) % count) return b;
    return -1;
}

// Reads back the features ClipFaces started from, from the ids it gave: a point on the reference face names the
// face; a clipped point names the incident edge; two points both clipped name the face's two vertices, two
// unclipped ones the incident edge's. One point alone on a side plane, or one unclipped point alone, is ambiguous.
// countA and countB are the polygons' vertex counts.
bool FeaturesOf(const Manifold& manifold, int32_t countA, int32_t countB, Features* features) {
    if (manifold.type == Manifold::e_circles || manifold.pointCount < 1 || manifold.pointCount > 2) return false;
    features->flip = manifold.type == Manifold::e_faceB;
    const int32_t count1 = features->flip ? countB : countA;
    const int32_t count2 = features->flip ? countA : countB;
    int32_t edge1 = -1, incident = -1;
    int32_t vertices1[2] = {-1, -1}, vertices2[2] = {-1, -1};
    int32_t n1 = 0, n2 = 0;
    for (int32_t i = 0; i < manifold.pointCount; ++i) {
        const ContactFeature cf = manifold.points[i].id.cf;
        // The features as (poly1's, poly2's).
        const uint8_t type1 = features->flip ? cf.typeB : cf.typeA, type2 = features->flip ? cf.typeA : cf.typeB;
        const int32_t index1 = features->flip ? cf.indexB : cf.indexA;
        const int32_t index2 = features->flip ? cf.indexA : cf.indexB;
        if (index1 >= count1 || index2 >= count2) return false;
        if (type1 == ContactFeature::e_face && type2 == ContactFeature::e_vertex) {
            edge1 = index1;
            vertices2[n2++] = index2;
        } else if (type1 == ContactFeature::e_vertex && type2 == ContactFeature::e_face) {
            incident = index2;
            vertices1[n1++] = index1;
        } else {
            return false;
        }
    }
    if (edge1 < 0) edge1 = n1 == 2 ? EdgeOf(vertices1[0], vertices1[1], count1) : -1;
    if (incident < 0) incident = n2 == 2 ? EdgeOf(vertices2[0], vertices2[1], count2) : -1;
    if (edge1 < 0 || incident < 0) return false;
    features->edge1 = edge1;
    features->incident = incident;
    return true;
}

} // namespace

void CollidePolygons(Manifold* manifold, WorldManifold* world, const PolygonShape* polyA, const Transform& xfA,
                     const PolygonShape* polyB, const Transform& xfB, float margin) {
    manifold->pointCount = 0;
    if (polyA->m_count < 3 || polyB->m_count < 3) return; // a polygon whose Set failed has no geometry
    const float totalRadius = polyA->m_radius + polyB->m_radius;

    int32_t edgeA = 0;
    const float cutoff = totalRadius + margin; // points up to margin apart are kept (speculative)
    const float separationA = FindMaxSeparation(&edgeA, polyA, xfA, polyB, xfB, cutoff);
    if (separationA > cutoff) return;

    int32_t edgeB = 0;
    const float separationB = FindMaxSeparation(&edgeB, polyB, xfB, polyA, xfA, cutoff);
    if (separationB > cutoff) return;

    // Prefer A's face unless B's is clearly better, so the reference face does not flicker between two
    // nearly equal choices (which would change the IDs and defeat warm starting).
    constexpr float tolerance = 0.1f * linearSlop;
    Features features;
    features.flip = separationB > separationA + tolerance;
    features.edge1 = features.flip ? edgeB : edgeA;
    features.incident = features.flip ? FindIncidentEdge(polyB, xfB, edgeB, polyA, xfA)
                                      : FindIncidentEdge(polyA, xfA, edgeA, polyB, xfB);
    ClipFaces(manifold, world, polyA, xfA, polyB, xfB, features, margin);
}

void CollidePolygons(Manifold* manifold, const PolygonShape* polyA, const Transform& xfA, const PolygonShape* polyB,
                     const Transform& xfB, float margin) {
    CollidePolygons(manifold, nullptr, polyA, xfA, polyB, xfB, margin);
}

bool CollidePolygonsWithFeatures(Manifold* manifold, WorldManifold* world, const Manifold& previous,
                                 const PolygonShape* polyA, const Transform& xfA, const PolygonShape* polyB,
                                 const Transform& xfB, float margin) {
    if (polyA->m_count < 3 || polyB->m_count < 3) return false;
    Features features;
    if (!FeaturesOf(previous, polyA->m_count, polyB->m_count, &features)) return false;
    ClipFaces(manifold, world, polyA, xfA, polyB, xfB, features, margin);
    return true;
}

bool CollidePolygonsWithFeatures(Manifold* manifold, const Manifold& previous, const PolygonShape* polyA,
                                 const Transform& xfA, const PolygonShape* polyB, const Transform& xfB, float margin) {
    return CollidePolygonsWithFeatures(manifold, nullptr, previous, polyA, xfA, polyB, xfB, margin);
}

} // namespace tumble
