#[test]
fn measure() {
    let (targets, swivels) = benches::many_inputs_f32(100_000);
    let (l1, l2) = (benches::L1 as f32, benches::L2 as f32);
    let (mut nan, mut miss, mut worst) = (0, 0, 0.0f32);
    for (t, s) in targets.iter().zip(&swivels) {
        let (qs, qe) = benches::natural::solve(l1, l2, [t.x, t.y, t.z], *s);
        if qs.iter().chain(&qe).any(|x| !x.is_finite()) {
            nan += 1;
            continue;
        }
        let qs = glam::Quat::from_xyzw(qs[0], qs[1], qs[2], qs[3]);
        let qe = glam::Quat::from_xyzw(qe[0], qe[1], qe[2], qe[3]);
        let wrist = qs * (glam::Vec3::Z * l1 + qe * (glam::Vec3::Z * l2));
        let e = (wrist - *t).length() / (l1 + l2);
        worst = worst.max(e);
        if e > 1e-5 {
            miss += 1;
        }
    }
    println!("nan {nan} miss {miss} worst {worst:e}");
}
