#!/usr/bin/python3
"""Draws a `drape run --dump` file as a PNG: cloths as shaded surfaces, spheres as balls, the ground
as a grid. A stand-in picture until the OpenGL renderer (`drape render`) exists.

    scripts/plot_dump.py SCENE.json DUMP.json OUT.png

Needs Debian's python3-matplotlib (apt-get install python3-matplotlib); the scene gives each cloth's
resolution and the camera.
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def view_angles(camera):
    """Elevation and azimuth (degrees) looking from camera.position to camera.target, y up."""
    px, py, pz = camera["position"]
    tx, ty, tz = camera["target"]
    dx, dy, dz = px - tx, py - ty, pz - tz
    elevation = math.degrees(math.atan2(dy, math.hypot(dx, dz)))
    # Drawn as matplotlib (X, Y, Z) = (x, -z, y), which keeps the frame right-handed with y up.
    azimuth = math.degrees(math.atan2(-dz, dx))
    return elevation, azimuth


def draw_cloth(ax, positions, nu, nv):
    p = np.array(positions).reshape(nv, nu, 3)
    ax.plot_surface(p[:, :, 0], -p[:, :, 2], p[:, :, 1], color="#d9534f", edgecolor="#7a1f1c", linewidth=0.15, alpha=0.8,
                    shade=True, antialiased=True)


def draw_sphere(ax, centre, radius):
    u, v = np.mgrid[0:2 * np.pi:16j, 0:np.pi:10j]
    x = centre[0] + radius * np.cos(u) * np.sin(v)
    y = centre[1] + radius * np.cos(v)
    z = centre[2] + radius * np.sin(u) * np.sin(v)
    ax.plot_surface(x, -z, y, color="#4a78c2", linewidth=0, shade=True)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    scene = json.load(open(sys.argv[1]))
    dump = json.load(open(sys.argv[2]))
    fig = plt.figure(figsize=(8, 5), dpi=100)
    ax = fig.add_subplot(projection="3d")
    resolutions = {c["name"]: c.get("resolution", [30, 30]) for c in scene["cloths"]}
    points = []
    for cloth in dump["cloths"]:
        nu, nv = resolutions[cloth["name"]]
        draw_cloth(ax, cloth["positions"], nu, nv)
        points += cloth["positions"]
    for sphere in dump["spheres"]:
        if sphere["active"]:
            draw_sphere(ax, sphere["position"], sphere["radius"])
            points.append(sphere["position"])
    p = np.array(points)
    low, high = p.min(axis=0) - 0.5, p.max(axis=0) + 0.5
    if "ground" in scene:
        g = scene["ground"].get("height", 0.0)
        low[1] = min(low[1], g)
        gx, gz = np.meshgrid(np.linspace(low[0], high[0], 12), np.linspace(low[2], high[2], 12))
        ax.plot_wireframe(gx, -gz, np.full_like(gx, g), color="#888888", linewidth=0.4)
    span = (high - low).max() / 2
    middle = (high + low) / 2
    ax.set_xlim(middle[0] - span, middle[0] + span)
    ax.set_ylim(-middle[2] - span, -middle[2] + span)
    ax.set_zlim(max(low[1], middle[1] - span), max(low[1], middle[1] - span) + 2 * span)
    ax.set_box_aspect((1, 1, 1), zoom=1.5)
    if "camera" in scene:
        elevation, azimuth = view_angles(scene["camera"])
        ax.view_init(elev=elevation, azim=azimuth)
    ax.set_axis_off()
    ax.set_title("%s at t = %.2f s" % (scene.get("description", "").split(":")[0], dump["time"]), fontsize=10)
    fig.tight_layout()
    fig.savefig(sys.argv[3])


if __name__ == "__main__":
    main()
