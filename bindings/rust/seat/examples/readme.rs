fn main() -> Result<(), seat::Error> {
    let mut ctx = seat::Context::new()?;
    let mut params = seat::ManikinParams::default();
    (params.stature_m, params.mass_kg) = (1.75, 75.0);
    params.pose = seat::sys::SEAT_POSE_UPRIGHT;
    let body = ctx.manikin(&params)?;
    let seat = ctx.generate(&body, None, &seat::GenerateParams::default())?;
    let share = seat.metrics()?.supported_weight_share;
    println!("supported share of body weight: {:.1} %", 100.0 * share);
    Ok(())
}
