"""Checks of an STL tool mesh: every shell closed and consistently, outwardly
oriented (each directed edge used once, its reverse once), and its size."""
import collections


def edge_report(tris):
    """(open or doubly used directed edges, shells' total signed volume)."""
    key = lambda p: tuple(round(c, 9) for c in p)  # noqa: E731
    count = collections.Counter()
    for a, b, c in tris:
        for u, v in ((a, b), (b, c), (c, a)):
            count[(key(u), key(v))] += 1
    bad = [e for e, n in count.items() if n != 1 or count.get((e[1], e[0]), 0) != 1]
    vol = sum((a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
               a[2] * (b[0] * c[1] - b[1] * c[0])) for a, b, c in tris) / 6.0
    return bad, vol
