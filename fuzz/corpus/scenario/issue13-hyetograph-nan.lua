hyetograph{{0/0, 1}}
