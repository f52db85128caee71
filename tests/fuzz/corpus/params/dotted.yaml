motion.l_nn: 0.4
accumulation.window: 0.1
ground.seed: 7
