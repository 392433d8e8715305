#!/usr/bin/env python3
"""Writes an ASCII STL file of a prism: a simple polygon in the x-y plane extruded along z.

    tools/make_stl.py --polygon "0,0 1.4,0 0,1.4" --z 0 0.24 -o scenes/data/slope.stl

The polygon's vertices (m) may run either way round and may be concave; the prism's triangles run
counter-clockwise seen from outside, as Impulse's STL reader requires. The caps are triangulated by
ear clipping. The shipped 3D scenes' STL files are made with this tool (each scene's _comment says
with which arguments).
"""
import argparse
import sys


def signed_area(points):
    return 0.5 * sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1]))


def inside_triangle(p, a, b, c):
    def side(u, v, w):
        return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0])
    return side(a, b, p) >= 0 and side(b, c, p) >= 0 and side(c, a, p) >= 0


def ear_clip(points):
    """Triangles (index triples, counter-clockwise) of a counter-clockwise simple polygon."""
    remaining = list(range(len(points)))
    triangles = []
    while len(remaining) > 3:
        for k in range(len(remaining)):
            i, j, l = remaining[k - 1], remaining[k], remaining[(k + 1) % len(remaining)]
            a, b, c = points[i], points[j], points[l]
            convex = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) > 0
            if convex and not any(inside_triangle(points[m], a, b, c) for m in remaining if m not in (i, j, l)):
                triangles.append((i, j, l))
                remaining.pop(k)
                break
        else:
            sys.exit("make_stl.py: the polygon intersects itself (no ear left to clip)")
    triangles.append(tuple(remaining))
    return triangles


def prism(points, z0, z1):
    if signed_area(points) < 0:
        points = points[::-1]
    n = len(points)
    vertices = [(x, y, z0) for x, y in points] + [(x, y, z1) for x, y in points]
    facets = []
    for i in range(n):
        j = (i + 1) % n
        facets += [(i, j, n + j), (i, n + j, n + i)]
    for a, b, c in ear_clip(points):
        facets += [(a, c, b), (n + a, n + b, n + c)]  # bottom faces -z, top +z
    return vertices, facets


def write_ascii_stl(path, vertices, facets, name):
    with open(path, "w") as out:
        out.write(f"solid {name}\n")
        for facet in facets:
            a, b, c = (vertices[k] for k in facet)
            u = [b[d] - a[d] for d in range(3)]
            v = [c[d] - a[d] for d in range(3)]
            n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            length = sum(x * x for x in n) ** 0.5
            out.write("facet normal {:.9g} {:.9g} {:.9g}\n outer loop\n".format(*(x / length for x in n)))
            for p in (a, b, c):
                out.write("  vertex {:.9g} {:.9g} {:.9g}\n".format(*p))
            out.write(" endloop\nendfacet\n")
        out.write(f"endsolid {name}\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--polygon", required=True, help='vertices "x,y x,y ..." in m, at least 3')
    parser.add_argument("--z", nargs=2, type=float, required=True, metavar=("Z0", "Z1"), help="extrusion range, m")
    parser.add_argument("-o", "--output", required=True, help="the STL file to write")
    args = parser.parse_args()
    try:
        points = [tuple(float(c) for c in vertex.split(",")) for vertex in args.polygon.split()]
    except ValueError:
        sys.exit(f"make_stl.py: --polygon: expected \"x,y x,y ...\", found \"{args.polygon}\"")
    if len(points) < 3 or any(len(p) != 2 for p in points) or abs(signed_area(points)) == 0:
        sys.exit("make_stl.py: --polygon: expected at least 3 vertices x,y enclosing an area")
    z0, z1 = args.z
    if not z1 > z0:
        sys.exit(f"make_stl.py: --z: expected Z1 > Z0, found {z0} and {z1}")
    vertices, facets = prism(points, z0, z1)
    write_ascii_stl(args.output, vertices, facets, "prism")
    print(f"{args.output}: {len(facets)} triangles, prism of {len(points)} vertices from z = {z0} to {z1} m")


if __name__ == "__main__":
    main()
