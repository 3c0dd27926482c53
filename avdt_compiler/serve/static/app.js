// placeholder until the bundle is built
