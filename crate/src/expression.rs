//! Numbers typed as expressions: `30°`, `pi/6`, `sqrt(3)/2`, `2·cos(45 deg)`, `1.5e-3`.
//!
//! Grammar (precedence from low to high; `^` is right-associative and binds tighter than a
//! leading minus, so −2^2 = −4):
//!
//! ```text
//! sum     := product (("+" | "-" | "−") product)*
//! product := unary (("*" | "×" | "·" | "/" | "÷") unary | implicit)*    (2pi, 3sqrt(2), 2(1+1))
//! unary   := ("-" | "−" | "+") unary | power
//! power   := postfix ("^" unary)?
//! postfix := atom ("°" | "deg" | "rad")*
//! atom    := number | "pi" | "π" | "e" | "(" sum ")" | function "(" sum ("," sum)? ")"
//!          | "√" atom
//! ```
//!
//! Functions: sqrt, sin, cos, tan, cot, sec, csc, asin, acos, atan, atan2(y, x), abs, ln, exp.
//! Trigonometric functions take radians; `°`/`deg` converts to radians, and marks the value as
//! an angle with an explicit unit (it then overrides the field's default unit).
//!
//! The work is bounded: at most [`MAX_LEN`] characters and [`MAX_DEPTH`] nested levels, so no
//! input can make it hang or overflow the stack. Errors give the column (from 1).

/// Longer input is refused before it is read.
pub const MAX_LEN: usize = 1000;
/// Deeper nesting (parentheses, function calls, unary signs) is refused.
pub const MAX_DEPTH: usize = 64;

/// What an expression evaluated to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluated {
    pub value: f64,
    /// The expression carried its own angle unit (`°`, `deg` or `rad`): `value` is in radians.
    pub explicit_angle: bool,
}

/// Why an expression could not be read: the message and the column (from 1) where it went wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExprError {
    pub message: String,
    pub column: usize,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Tok {
    Num(f64),
    Ident(usize, usize), // byte range in the source
    Op(char),
    LParen,
    RParen,
    Comma,
    End,
}

struct Lexer<'a> {
    src: &'a str,
    toks: Vec<(Tok, usize)>, // token and its column (chars, from 1)
}

fn is_ident_char(c: char) -> bool {
    c.is_alphabetic() || c == '_'
}

impl<'a> Lexer<'a> {
    fn lex(src: &'a str) -> Result<Lexer<'a>, ExprError> {
        let mut toks = Vec::new();
        let chars: Vec<(usize, char)> = src.char_indices().collect();
        let mut i = 0;
        while i < chars.len() {
            let (byte, c) = chars[i];
            let col = i + 1;
            if c.is_whitespace() {
                i += 1;
                continue;
            }
            if c.is_ascii_digit()
                || (c == '.' && chars.get(i + 1).is_some_and(|(_, d)| d.is_ascii_digit()))
            {
                let start = i;
                while i < chars.len() && (chars[i].1.is_ascii_digit() || chars[i].1 == '.') {
                    i += 1;
                }
                // An exponent: e or E, an optional sign, then digits (else the e is Euler's e).
                if i < chars.len() && matches!(chars[i].1, 'e' | 'E') {
                    let mut j = i + 1;
                    if j < chars.len() && matches!(chars[j].1, '+' | '-' | '−') {
                        j += 1;
                    }
                    if j < chars.len() && chars[j].1.is_ascii_digit() {
                        while j < chars.len() && chars[j].1.is_ascii_digit() {
                            j += 1;
                        }
                        i = j;
                    }
                }
                let end_byte = chars.get(i).map_or(src.len(), |(b, _)| *b);
                let text = src[chars[start].0..end_byte].replace('−', "-");
                let v: f64 = text.parse().map_err(|_| ExprError {
                    message: format!(
                        "“{}” is not a number",
                        text.chars().take(24).collect::<String>()
                    ),
                    column: start + 1,
                })?;
                toks.push((Tok::Num(v), start + 1));
                continue;
            }
            if is_ident_char(c) && c != 'π' && c != '√' {
                let start = i;
                while i < chars.len()
                    && (is_ident_char(chars[i].1) || chars[i].1.is_ascii_digit())
                    && chars[i].1 != 'π'
                {
                    i += 1;
                }
                let end_byte = chars.get(i).map_or(src.len(), |(b, _)| *b);
                toks.push((Tok::Ident(byte, end_byte), start + 1));
                continue;
            }
            let tok = match c {
                '(' | '[' => Tok::LParen,
                ')' | ']' => Tok::RParen,
                ',' => Tok::Comma,
                '+' | '-' | '−' | '*' | '×' | '·' | '⋅' | '/' | '÷' | '^' | '°' | '√' | 'π' => {
                    Tok::Op(c)
                }
                _ => {
                    return Err(ExprError {
                        message: format!("unexpected “{c}”"),
                        column: col,
                    });
                }
            };
            toks.push((tok, col));
            i += 1;
        }
        toks.push((Tok::End, chars.len() + 1));
        Ok(Lexer { src, toks })
    }
}

struct Parser<'a> {
    lex: Lexer<'a>,
    pos: usize,
    depth: usize,
    explicit_angle: bool,
}

const FUNCTIONS: [&str; 14] = [
    "sqrt", "sin", "cos", "tan", "cot", "sec", "csc", "asin", "acos", "atan", "atan2", "abs", "ln",
    "exp",
];

impl<'a> Parser<'a> {
    fn peek(&self) -> Tok {
        self.lex.toks[self.pos].0
    }

    fn col(&self) -> usize {
        self.lex.toks[self.pos].1
    }

    fn ident(&self, t: Tok) -> &'a str {
        match t {
            Tok::Ident(a, b) => &self.lex.src[a..b],
            _ => "",
        }
    }

    fn describe(&self, t: Tok) -> String {
        match t {
            Tok::Num(v) => format!("the number {v}"),
            Tok::Ident(..) => format!("“{}”", self.ident(t)),
            Tok::Op(c) => format!("“{c}”"),
            Tok::LParen => "“(”".into(),
            Tok::RParen => "“)”".into(),
            Tok::Comma => "“,”".into(),
            Tok::End => "the end".into(),
        }
    }

    fn unexpected(&self) -> ExprError {
        let t = self.peek();
        let message = match t {
            Tok::End => "the expression ends too soon".to_string(),
            _ => format!("unexpected {}", self.describe(t)),
        };
        ExprError {
            message,
            column: self.col(),
        }
    }

    fn enter(&mut self) -> Result<(), ExprError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(ExprError {
                message: format!("more than {MAX_DEPTH} nested levels"),
                column: self.col(),
            });
        }
        Ok(())
    }

    fn sum(&mut self) -> Result<f64, ExprError> {
        self.enter()?;
        let mut v = self.product()?;
        loop {
            match self.peek() {
                Tok::Op('+') => {
                    self.pos += 1;
                    v += self.product()?;
                }
                Tok::Op('-') | Tok::Op('−') => {
                    self.pos += 1;
                    v -= self.product()?;
                }
                _ => break,
            }
        }
        self.depth -= 1;
        Ok(v)
    }

    fn starts_atom(&self) -> bool {
        matches!(
            self.peek(),
            Tok::Num(_) | Tok::Ident(..) | Tok::LParen | Tok::Op('π') | Tok::Op('√')
        )
    }

    fn product(&mut self) -> Result<f64, ExprError> {
        let mut v = self.unary()?;
        loop {
            match self.peek() {
                Tok::Op('*') | Tok::Op('×') | Tok::Op('·') | Tok::Op('⋅') => {
                    self.pos += 1;
                    v *= self.unary()?;
                }
                Tok::Op('/') | Tok::Op('÷') => {
                    self.pos += 1;
                    let col = self.col();
                    let d = self.unary()?;
                    if d == 0.0 {
                        return Err(ExprError {
                            message: "division by zero".into(),
                            column: col,
                        });
                    }
                    v /= d;
                }
                // Implicit multiplication: 2pi, 3sqrt(2), 2(1 + 1). Units are not factors, and two
                // numbers side by side ("1 2") are a typo rather than a product.
                _ if self.starts_atom()
                    && !self.is_unit()
                    && !matches!(self.peek(), Tok::Num(_)) =>
                {
                    v *= self.power()?;
                }
                _ => break,
            }
        }
        Ok(v)
    }

    fn is_unit(&self) -> bool {
        matches!(self.ident(self.peek()), "deg" | "rad")
    }

    fn unary(&mut self) -> Result<f64, ExprError> {
        match self.peek() {
            Tok::Op('-') | Tok::Op('−') => {
                self.pos += 1;
                self.enter()?;
                let v = -self.unary()?;
                self.depth -= 1;
                Ok(v)
            }
            Tok::Op('+') => {
                self.pos += 1;
                self.enter()?;
                let v = self.unary()?;
                self.depth -= 1;
                Ok(v)
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<f64, ExprError> {
        let base = self.postfix()?;
        if self.peek() == Tok::Op('^') {
            self.pos += 1;
            self.enter()?;
            let e = self.unary()?;
            self.depth -= 1;
            return Ok(base.powf(e));
        }
        Ok(base)
    }

    fn postfix(&mut self) -> Result<f64, ExprError> {
        let mut v = self.atom()?;
        loop {
            match self.peek() {
                Tok::Op('°') => {
                    self.pos += 1;
                    v = v.to_radians();
                    self.explicit_angle = true;
                }
                t if self.ident(t) == "deg" => {
                    self.pos += 1;
                    v = v.to_radians();
                    self.explicit_angle = true;
                }
                t if self.ident(t) == "rad" => {
                    self.pos += 1;
                    self.explicit_angle = true;
                }
                _ => return Ok(v),
            }
        }
    }

    fn consume(&mut self, want: Tok, what: &str) -> Result<(), ExprError> {
        if self.peek() == want {
            self.pos += 1;
            Ok(())
        } else {
            let found = self.describe(self.peek());
            Err(ExprError {
                message: format!("expected {what} but found {found}"),
                column: self.col(),
            })
        }
    }

    fn atom(&mut self) -> Result<f64, ExprError> {
        let t = self.peek();
        let col = self.col();
        match t {
            Tok::Num(v) => {
                self.pos += 1;
                Ok(v)
            }
            Tok::Op('π') => {
                self.pos += 1;
                Ok(std::f64::consts::PI)
            }
            Tok::Op('√') => {
                self.pos += 1;
                self.enter()?;
                let v = self.postfix()?;
                self.depth -= 1;
                checked_sqrt(v, col)
            }
            Tok::LParen => {
                self.pos += 1;
                let v = self.sum()?;
                self.consume(Tok::RParen, "“)”")?;
                Ok(v)
            }
            Tok::Ident(..) => {
                let name = self.ident(t).to_ascii_lowercase();
                self.pos += 1;
                match name.as_str() {
                    "pi" => return Ok(std::f64::consts::PI),
                    "e" => return Ok(std::f64::consts::E),
                    _ => {}
                }
                if !FUNCTIONS.contains(&name.as_str()) {
                    return Err(ExprError {
                        message: format!("“{}” is not a known name (pi, e, sqrt, sin, cos, tan, cot, sec, csc, asin, acos, atan, atan2, abs, ln, exp)", self.ident(t).chars().take(16).collect::<String>()),
                        column: col,
                    });
                }
                if self.peek() != Tok::LParen && name != "atan2" {
                    // sin 30°, cos x: a function applied to what follows, as written on paper.
                    self.enter()?;
                    let a = self.power()?;
                    self.depth -= 1;
                    return apply(&name, a, None, col);
                }
                self.consume(Tok::LParen, &format!("“(” after {name}"))?;
                self.enter()?;
                let a = self.sum()?;
                let b = if name == "atan2" {
                    self.consume(Tok::Comma, "“,” between atan2's two arguments")?;
                    Some(self.sum()?)
                } else {
                    None
                };
                self.consume(Tok::RParen, "“)”")?;
                self.depth -= 1;
                apply(&name, a, b, col)
            }
            _ => Err(self.unexpected()),
        }
    }
}

fn checked_sqrt(v: f64, column: usize) -> Result<f64, ExprError> {
    if v < 0.0 {
        Err(ExprError {
            message: "the square root of a negative number is not real".into(),
            column,
        })
    } else {
        Ok(v.sqrt())
    }
}

fn apply(name: &str, a: f64, b: Option<f64>, column: usize) -> Result<f64, ExprError> {
    let domain = |ok: bool, what: &str| {
        if ok {
            Ok(())
        } else {
            Err(ExprError {
                message: what.into(),
                column,
            })
        }
    };
    Ok(match name {
        "sqrt" => return checked_sqrt(a, column),
        "sin" => a.sin(),
        "cos" => a.cos(),
        "tan" => a.tan(),
        "cot" => 1.0 / a.tan(),
        "sec" => 1.0 / a.cos(),
        "csc" => 1.0 / a.sin(),
        "asin" => {
            domain(
                (-1.0..=1.0).contains(&a),
                "asin takes a value between −1 and 1",
            )?;
            a.asin()
        }
        "acos" => {
            domain(
                (-1.0..=1.0).contains(&a),
                "acos takes a value between −1 and 1",
            )?;
            a.acos()
        }
        "atan" => a.atan(),
        "atan2" => a.atan2(b.unwrap_or(1.0)),
        "abs" => a.abs(),
        "ln" => {
            domain(a > 0.0, "ln takes a positive value")?;
            a.ln()
        }
        _ => a.exp(), // "exp", the only name left (FUNCTIONS was checked)
    })
}

/// Evaluates an expression.
///
/// # Errors
/// Empty or too long input, a syntax error (with its column), an unknown name, a value out of a
/// function's domain, division by zero, or a result that is not a finite number.
pub fn evaluate(text: &str) -> Result<Evaluated, ExprError> {
    if text.chars().count() > MAX_LEN {
        return Err(ExprError {
            message: format!("longer than {MAX_LEN} characters"),
            column: MAX_LEN + 1,
        });
    }
    if text.trim().is_empty() {
        return Err(ExprError {
            message: "empty".into(),
            column: 1,
        });
    }
    let lex = Lexer::lex(text)?;
    let mut p = Parser {
        lex,
        pos: 0,
        depth: 0,
        explicit_angle: false,
    };
    let value = p.sum()?;
    if p.peek() != Tok::End {
        return Err(p.unexpected());
    }
    if !value.is_finite() {
        return Err(ExprError {
            message: "the result is too large for a 64-bit number (or not a number)".into(),
            column: 1,
        });
    }
    Ok(Evaluated {
        value,
        explicit_angle: p.explicit_angle,
    })
}
