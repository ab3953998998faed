// srefl_pcg3d: three 32-bit hashes of three 32-bit words (Jarzynski & Olano, "Hash Functions for
// GPU Rendering", JCGT 9(3) 2020: pcg3d, the best quality/cost of their survey that gives three
// outputs at once). Used by the brute force to draw photon k of pair p as an independent random
// sample without state: srefl_pcg3d(uvec3(k, p, seed)).
#ifndef SREFL_PCG3D
#define SREFL_PCG3D
uvec3 srefl_pcg3d(uvec3 v) {
    v = v * 1664525u + 1013904223u;
    v.x += v.y * v.z;
    v.y += v.z * v.x;
    v.z += v.x * v.y;
    v ^= v >> 16u;
    v.x += v.y * v.z;
    v.y += v.z * v.x;
    v.z += v.x * v.y;
    return v;
}
#endif
