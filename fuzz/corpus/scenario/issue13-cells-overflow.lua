set { slope_length = 65536, slope_width = 65536, surface_cell = 4096 }
