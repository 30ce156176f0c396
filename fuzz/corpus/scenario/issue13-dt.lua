set { dt = 1e-300 }
