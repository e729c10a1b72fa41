T: !!str 0.01
