set { grid_nx = 65536, grid_ny = 65537, slope_length = 65536, slope_width = 65537 }
