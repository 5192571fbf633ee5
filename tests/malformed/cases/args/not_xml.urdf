robot: {links: [palm]}
