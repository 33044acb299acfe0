import seat

with seat.Context() as ctx:
    body = ctx.manikin(stature_m=1.75, mass_kg=75, pose="upright")
    result = ctx.generate(body)
    share = result.metrics().supported_weight_share
    print("supported share of body weight: %.1f %%" % (100 * share))
