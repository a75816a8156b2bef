// The suite's algorithms, each as pygae/clifford's g3c tools compute it (their names), in
// `cga!` syntax. `I5` is `e12345`, `no` is `-e0`, `ninf` is `einf`,
// `normalise_n_minus_1(x)` is `-x / scalar(x | einf)`, `meet(a, b)` is `a & b` and
// `x.normal()` is `normalize(x)`. Where a result is typed `Point`, the macro proves it a
// normalised null point through the named values; the end points of a point pair and the
// midpoint are not: their nullness needs `|T²| = T²` (a real intersection), a fact of the
// inputs' domain that `abs` does not state.
suite! {
    // Bound on the reference side by `reference::blades`, in this order.
    blades (e0, einf, e1, e2, e3, e123, e12345);

    /// `get_center_from_sphere` of the sphere through four points, normalised.
    fn sphere_centre(ax, ay, az, bx, by, bz, cx, cy, cz, dx, dy, dz) {
        let sphere = up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz) ^ up(dx, dy, dz);
        let centre = grade(sphere * einf * sphere, 1);
        let centre: Point = -centre / scalar(centre | einf);
        let centre: Multivector = centre;
        centre
    }

    /// `get_radius_from_sphere` of the sphere through four points.
    fn sphere_radius(ax, ay, az, bx, by, bz, cx, cy, cz, dx, dy, dz) {
        let sphere = up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz) ^ up(dx, dy, dz);
        let dual_sphere = sphere * e12345;
        let dual_sphere = dual_sphere / scalar(-(dual_sphere | einf));
        let radius: Multivector = sqrt(abs(scalar(dual_sphere * dual_sphere)));
        radius
    }

    /// `get_nearest_plane_point` of the plane through three points.
    fn nearest_plane_point(ax, ay, az, bx, by, bz, cx, cy, cz) {
        let plane = normalize(up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz) ^ einf);
        let distance = scalar((plane * e12345) | -e0);
        let normal = plane * e12345 - distance * einf;
        let nearest: Multivector = distance * normal + 0.5 * distance * distance * einf + e0;
        nearest
    }

    /// `get_plane_normal` of the plane through three points.
    fn plane_normal(ax, ay, az, bx, by, bz, cx, cy, cz) {
        let plane = normalize(up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz) ^ einf);
        let distance = scalar((plane * e12345) | -e0);
        let normal: Multivector = plane * e12345 - distance * einf;
        normal
    }

    /// A point reflected in the plane through three points (`-π X π`, π the unit dual plane).
    fn reflect_in_plane(x, y, z, ax, ay, az, bx, by, bz, cx, cy, cz) {
        let plane = normalize(dual(up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz) ^ einf));
        let reflected: Point = -(plane * up(x, y, z) * plane);
        let reflected: Multivector = reflected;
        reflected
    }

    /// A point rotated by π about the line through two points (`L X L`, L unit).
    fn reflect_in_line(x, y, z, ax, ay, az, bx, by, bz) {
        let line = normalize(dual(up(ax, ay, az) ^ up(bx, by, bz) ^ einf));
        let reflected: Multivector = line * up(x, y, z) * line;
        reflected
    }

    /// `intersect_line_and_plane_to_point`: the line through two points meets the plane
    /// through three, and the flat point's position is read off.
    fn line_plane_point(ax, ay, az, bx, by, bz, cx, cy, cz, dx, dy, dz, fx, fy, fz) {
        let line = up(ax, ay, az) ^ up(bx, by, bz) ^ einf;
        let plane = up(cx, cy, cz) ^ up(dx, dy, dz) ^ up(fx, fy, fz) ^ einf;
        let flat_point = line & plane;
        let point: Multivector = down(e0 << flat_point);
        point
    }

    /// `point_pair_to_end_points` (the first) of the line through two points meeting the
    /// sphere through four.
    fn line_sphere_point(ax, ay, az, bx, by, bz, cx, cy, cz, dx, dy, dz, fx, fy, fz, gx, gy, gz) {
        let line = up(ax, ay, az) ^ up(bx, by, bz) ^ einf;
        let sphere = up(cx, cy, cz) ^ up(dx, dy, dz) ^ up(fx, fy, fz) ^ up(gx, gy, gz);
        let pair = line & sphere;
        let beta = sqrt(abs(scalar(pair * pair)));
        let f = pair / beta;
        let projector = 0.5 * f + 0.5;
        let end = projector * (pair | einf);
        let end: Multivector = -end / scalar(end | einf);
        end
    }

    /// `point_pair_to_end_points` (the first) of the circle through three points meeting the
    /// plane through three.
    fn circle_plane_point(ax, ay, az, bx, by, bz, cx, cy, cz, dx, dy, dz, fx, fy, fz, gx, gy, gz) {
        let circle = up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz);
        let plane = up(dx, dy, dz) ^ up(fx, fy, fz) ^ up(gx, gy, gz) ^ einf;
        let pair = circle & plane;
        let beta = sqrt(abs(scalar(pair * pair)));
        let f = pair / beta;
        let projector = 0.5 * f + 0.5;
        let end = projector * (pair | einf);
        let end: Multivector = -end / scalar(end | einf);
        end
    }

    /// `midpoint_between_lines` (Hadfield and Lasenby) of the lines through two pairs of points.
    fn midpoint_between_lines(ax, ay, az, bx, by, bz, cx, cy, cz, dx, dy, dz) {
        let l1 = normalize(up(ax, ay, az) ^ up(bx, by, bz) ^ einf);
        let l2 = normalize(up(cx, cy, cz) ^ up(dx, dy, dz) ^ einf);
        let l3 = normalize(l1 + l2);
        let ldd = normalize(l1 - l2);
        let xdd = ldd * -e0 * ldd + -e0;
        let xddd = l3 * xdd * l3;
        let pd = 0.5 * (xdd + xddd);
        let p = -(pd * einf * pd);
        let imt = pd | einf;
        let s = grade(p / (2.0 * scalar(imt * imt)), 1);
        let midpoint = grade(s * einf * s, 1);
        let midpoint: Multivector = -midpoint / scalar(midpoint | einf);
        midpoint
    }

    /// `project_points_to_line`: a point projected on the line through two points.
    fn project_to_line(x, y, z, ax, ay, az, bx, by, bz) {
        let line = up(ax, ay, az) ^ up(bx, by, bz) ^ einf;
        let pair = up(x, y, z) | line;
        let projected = grade(pair * einf * pair, 1);
        let projected: Point = -projected / scalar(projected | einf);
        let projected: Multivector = projected;
        projected
    }

    /// `project_points_to_plane`: a point projected on the plane through three points.
    fn project_to_plane(x, y, z, ax, ay, az, bx, by, bz, cx, cy, cz) {
        let plane = up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz) ^ einf;
        let projected = (up(x, y, z) | plane) * plane;
        let projected = grade(projected * einf * projected, 1);
        let projected: Point = -projected / scalar(projected | einf);
        let projected: Multivector = projected;
        projected
    }

    /// `circle_to_sphere`: the sphere whose equator is the circle through three points.
    fn circle_to_sphere(ax, ay, az, bx, by, bz, cx, cy, cz) {
        let circle = up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz);
        let circle_plane = normalize(circle ^ einf);
        let sphere: Multivector = circle * circle_plane * e12345;
        sphere
    }

    /// `get_circle_in_euc`'s radius of the circle through three points.
    fn circle_radius(ax, ay, az, bx, by, bz, cx, cy, cz) {
        let circle = up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz);
        let circle_plane = normalize(circle ^ einf);
        let in_plane_dual = circle * circle_plane;
        let magnitude = scalar(in_plane_dual | einf);
        let in_plane_dual = -in_plane_dual / magnitude;
        let radius: Multivector = sqrt(abs(scalar(in_plane_dual * in_plane_dual)));
        radius
    }

    /// `get_center_from_sphere` applied to the circle through three points, normalised.
    fn circle_centre(ax, ay, az, bx, by, bz, cx, cy, cz) {
        let circle = up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz);
        let centre = grade(circle * einf * circle, 1);
        let centre: Point = -centre / scalar(centre | einf);
        let centre: Multivector = centre;
        centre
    }

    /// `line_to_point_and_direction`'s point: the point of the line through two points
    /// nearest the origin.
    fn line_nearest_point(ax, ay, az, bx, by, bz) {
        let line = normalize(up(ax, ay, az) ^ up(bx, by, bz) ^ einf);
        let line_star = line * e12345;
        let t = line_star | -e0;
        let direction = -(line_star - t * einf) * e123;
        let point: Multivector = (t ^ direction) * e123;
        point
    }

    /// `euc_dist` of two points.
    fn distance(ax, ay, az, bx, by, bz) {
        let d: Multivector = sqrt(-2.0 * scalar(up(ax, ay, az) | up(bx, by, bz)));
        d
    }

    /// `generate_translation_rotor` applied to the sphere through four points.
    fn translate_sphere(tx, ty, tz, ax, ay, az, bx, by, bz, cx, cy, cz, dx, dy, dz) {
        let sphere = up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz) ^ up(dx, dy, dz);
        let translator = 1.0 + 0.5 * einf * (tx * e1 + ty * e2 + tz * e3);
        let moved: Multivector = translator * sphere * reverse(translator);
        moved
    }

    /// The rotor taking one unit dual plane to another (`normalize(1 + π₂ π₁)`), planes
    /// through three points each.
    fn rotor_between_planes(ax, ay, az, bx, by, bz, cx, cy, cz, dx, dy, dz, fx, fy, fz, gx, gy, gz) {
        let p1 = normalize(dual(up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz) ^ einf));
        let p2 = normalize(dual(up(dx, dy, dz) ^ up(fx, fy, fz) ^ up(gx, gy, gz) ^ einf));
        let rotor: Multivector = normalize(1.0 + p2 * p1);
        rotor
    }

    /// `sphere_line_intersect`'s test value `(m | m)` of the line through two points and the
    /// sphere through four.
    fn sphere_line_test(ax, ay, az, bx, by, bz, cx, cy, cz, dx, dy, dz, fx, fy, fz, gx, gy, gz) {
        let line = up(ax, ay, az) ^ up(bx, by, bz) ^ einf;
        let sphere = up(cx, cy, cz) ^ up(dx, dy, dz) ^ up(fx, fy, fz) ^ up(gx, gy, gz);
        let m = sphere & line;
        let test: Multivector = scalar(m | m);
        test
    }

    /// `point_beyond_plane`'s value `(X | (I5 π))` for the plane through three points.
    fn point_beyond_plane(x, y, z, ax, ay, az, bx, by, bz, cx, cy, cz) {
        let plane = up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz) ^ einf;
        let side: Multivector = scalar(up(x, y, z) | (e12345 * plane));
        side
    }

    /// A point rotated by the rotor between two directions (`normalize(1 + b a)`, a and b unit).
    fn rotate_point(x, y, z, ax, ay, az, bx, by, bz) {
        let a = normalize(ax * e1 + ay * e2 + az * e3);
        let b = normalize(bx * e1 + by * e2 + bz * e3);
        let rotor = normalize(1.0 + b * a);
        let rotated: Multivector = rotor * up(x, y, z) * reverse(rotor);
        rotated
    }

    /// The circle where two spheres (centres and radii) meet, and its radius as
    /// `get_circle_in_euc` computes it.
    fn sphere_sphere_circle_radius(ax, ay, az, r1, bx, by, bz, r2) {
        let s1 = up(ax, ay, az) - 0.5 * r1 * r1 * einf;
        let s2 = up(bx, by, bz) - 0.5 * r2 * r2 * einf;
        let circle = undual(s1 ^ s2);
        let circle_plane = normalize(circle ^ einf);
        let in_plane_dual = circle * circle_plane;
        let magnitude = scalar(in_plane_dual | einf);
        let in_plane_dual = -in_plane_dual / magnitude;
        let radius: Multivector = sqrt(abs(scalar(in_plane_dual * in_plane_dual)));
        radius
    }

    /// The sphere through four points moved by the rotor between two directions.
    fn rotate_sphere(ax, ay, az, bx, by, bz, cx, cy, cz, dx, dy, dz, ux, uy, uz, vx, vy, vz) {
        let sphere = up(ax, ay, az) ^ up(bx, by, bz) ^ up(cx, cy, cz) ^ up(dx, dy, dz);
        let u = normalize(ux * e1 + uy * e2 + uz * e3);
        let v = normalize(vx * e1 + vy * e2 + vz * e3);
        let rotor = normalize(1.0 + v * u);
        let moved: Multivector = rotor * sphere * reverse(rotor);
        moved
    }
}
