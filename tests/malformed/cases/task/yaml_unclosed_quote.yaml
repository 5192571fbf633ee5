robot: {plugin: "free_spheres}
mechanics: {plugin: quasistatic}
