hyetograph { {0, 1}, {20, 3}, {40, 0} }
