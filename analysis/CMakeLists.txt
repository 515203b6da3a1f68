# analysis (see issue 4)
