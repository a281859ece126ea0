#!/usr/bin/python3
"""Writes the `detour` suite's Tolman maze (Tolman & Honzik's three-path detour maze, as the
authors' follow-up on dynamic cognitive maps tests it) as three haif map files
(docs/MAP_FORMAT.md): the open maze, the maze with block A and the maze with block B.

The maze, in rooms (S start, G goal with the white tile; '-' and '|' doors, no mark no door):

        L2 - J    -    -
        |    |
        L1   M         R3 ... (R2 below, R4 above)
        |    |         |
        L0 - S  - R0 - R1

laid out as a 4x4 grid of rooms (rows from the top):

    row 0:   .   G - R5 - R4
                 |         |
    row 1:   L2- J         R3
             |   |         |
    row 2:   L1  M         R2
             |   |         |
    row 3:   L0- S - R0 - R1

Path 1 (S M J G, 3 room moves) is the shortest, path 2 (S L0 L1 L2 J G, 5) joins it in J, path 3
(S R0 R1 R2 R3 R4 R5 G, 7) shares no room with them. Block A walls up the door M-J: path 1 only
is cut, path 2 is the detour. Block B walls up the door J-G, on the part paths 1 and 2 share: only
path 3 is left (Tolman's insight test). Rooms are 4x4 tiles, 9 cells apart, joined by corridors of
5 cells with a door in the middle, as the generated mazes; each door sits at a place along its
room's wall of its own, so that the rooms differ in shape.

Usage: tools/detour_maps.py [OUT_DIR]   (default env/maps)
"""
import os
import sys

ROOM = 4    # floor tiles per room side
PERIOD = 9  # cells from one room's first column to the next room's
COLOURS = "rgbpye"

# (row, col) -> (name, colour index).
ROOMS = {
    (0, 1): ("G", 3), (0, 2): ("R5", 5), (0, 3): ("R4", 4),
    (1, 0): ("L2", 0), (1, 1): ("J", 2), (1, 3): ("R3", 2),
    (2, 0): ("L1", 5), (2, 1): ("M", 1), (2, 3): ("R2", 5),
    (3, 0): ("L0", 4), (3, 1): ("S", 0), (3, 2): ("R0", 4), (3, 3): ("R1", 1),
}
DOORS = [("S", "M"), ("M", "J"), ("J", "G"),
         ("S", "L0"), ("L0", "L1"), ("L1", "L2"), ("L2", "J"),
         ("S", "R0"), ("R0", "R1"), ("R1", "R2"), ("R2", "R3"), ("R3", "R4"), ("R4", "R5"), ("R5", "G")]
BLOCKS = {"a": ("M", "J"), "b": ("J", "G")}
GOAL_TILE = (1, 1)  # within G, from its top-left floor tile
START = ("S", 1, 2, "north")  # room, tile x, tile y, facing


def door_offset(row, col, horizontal):
    return (row * 3 + col * 5 + (0 if horizontal else 2)) % ROOM


def render(block):
    where = {name: rc for rc, (name, _) in ROOMS.items()}
    rows = 1 + max(r for r, _ in ROOMS)
    cols = 1 + max(c for _, c in ROOMS)
    width, height = PERIOD * cols - 3, PERIOD * rows - 3
    grid = [["#"] * width for _ in range(height)]
    for (r, c), (_, colour) in ROOMS.items():
        x0, y0 = 1 + PERIOD * c, 1 + PERIOD * r
        for y in range(y0, y0 + ROOM):
            for x in range(x0, x0 + ROOM):
                grid[y][x] = COLOURS[colour]
    door_cells = {}
    for a, b in DOORS:
        (ra, ca), (rb, cb) = sorted([where[a], where[b]])
        x0, y0 = 1 + PERIOD * ca, 1 + PERIOD * ra
        if ra == rb:  # corridor east of the first room
            y = y0 + door_offset(ra, ca, True)
            for x in range(x0 + ROOM, x0 + PERIOD):
                grid[y][x] = "."
            cell = (x0 + ROOM + 2, y)
        else:  # corridor south of it
            x = x0 + door_offset(ra, ca, False)
            for y in range(y0 + ROOM, y0 + PERIOD):
                grid[y][x] = "."
            cell = (x, y0 + ROOM + 2)
        grid[cell[1]][cell[0]] = "D"
        door_cells[frozenset((a, b))] = cell
    gr, gc = where["G"]
    grid[1 + PERIOD * gr + GOAL_TILE[1]][1 + PERIOD * gc + GOAL_TILE[0]] = "W"
    sr, sc = where[START[0]]
    start = (1 + PERIOD * sc + START[1], 1 + PERIOD * sr + START[2])
    lines = [
        "; The detour suite's Tolman maze (tools/detour_maps.py wrote this file): path 1 S M J G,",
        "; path 2 S L0 L1 L2 J G, path 3 S R0 R1 R2 R3 R4 R5 G (docs/ROBUSTNESS.md, \"detour\").",
    ]
    if block:
        a, b = BLOCKS[block]
        lines.append(f"; Block {block.upper()}: the door {a}-{b} is walled up after the exploration.")
    else:
        lines.append("; No block: the control condition.")
    lines += ["haif-map 1", f"size {width} {height}", f"start {start[0]} {start[1]} {START[3]}"]
    if block:
        x, y = door_cells[frozenset(BLOCKS[block])]
        lines.append(f"block {x} {y}")
    return "\n".join(lines + ["".join(row) for row in grid]) + "\n"


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "env", "maps"))
    for block in ["", "a", "b"]:
        path = os.path.join(out, "tolman_detour" + (f"_{block}" if block else "") + ".map")
        tmp = path + ".tmp"
        with open(tmp, "w") as f:
            f.write(render(block))
        os.replace(tmp, path)
        print(path)


if __name__ == "__main__":
    main()
