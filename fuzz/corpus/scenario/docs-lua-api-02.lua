set { slope_angle = 40, cohesion = 0.02, cohesion_noise = 0.005 }
set { lateral = "wall", time_scale_separation = true }
set { initial_saturation = 0.8, drainage_rate = 5e-4 }  -- a soil still wet from last week
