# render: filled in below
